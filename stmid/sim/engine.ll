; stmid shipped IR {"made_by": {"llvmlite": "0.50.0", "numba": "0.68.1"}, "sources": {"engine.py": "712ff90da5a2ed19fc3fc3ac331fd6e52712ee8cbd4ba6c90fda4ee51c0bf12f", "engine_layout.py": "3aa880080f81ded7eb30dddea3098d5234276cdc249d173291f2bcbcc5eecfed"}, "symbol": "cfunc._ZN5stmid3sim6engine10_step_runsB2v1B56c8tJTIeFIjxB2IKSgI4CrvQCk0Z4yRYcWsBAg6cJqBrMeIZJFEGM0QQAE10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a"}
; ModuleID = '_step_runs'
source_filename = "<string>"
target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-i128:128-f80:128-n8:16:32:64-S128"
target triple = "x86_64-unknown-linux-gnu"

@_ZN08NumbaEnv5stmid3sim6engine10_step_runsB2v1B56c8tJTIeFIjxB2IKSgI4CrvQCk0Z4yRYcWsBAg6cJqBrMeIZJFEGM0QQAE10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a = common local_unnamed_addr global ptr null
@PyExc_StopIteration = external global i8
@PyExc_SystemError = external global i8
@".const.unknown error when calling native function" = internal constant [43 x i8] c"unknown error when calling native function\00"
@".const.<numba.core.cpu.CPUContext>" = internal constant [28 x i8] c"<numba.core.cpu.CPUContext>\00"
@_ZN08NumbaEnv5numba7cpython8builtins6ol_min12_3clocals_3e4implB2v2B54c8tJTIeFIjxB2IKSgI4CrvQCk0Z4yRYcWsBAw4hWqFpgsIBZmgA_3dE15StarArgUniTupleIxLi2EE = common local_unnamed_addr global ptr null
@_ZN08NumbaEnv5numba7cpython8builtins6ol_int12_3clocals_3e4implB2v3B54c8tJTIeFIjxB2IKSgI4CrvQCk0Z4yRYcWsBAw4hWqFpgsIBZmgA_3dEd = common local_unnamed_addr global ptr null

; Function Attrs: nofree norecurse nosync nounwind memory(argmem: readwrite)
define noundef range(i32 -1, -2) i32 @_ZN5stmid3sim6engine10_step_runsB2v1B56c8tJTIeFIjxB2IKSgI4CrvQCk0Z4yRYcWsBAg6cJqBrMeIZJFEGM0QQAE10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a(ptr noalias writeonly captures(none) %retptr, ptr noalias readnone captures(none) %excinfo, ptr readonly captures(none) %arg.prm, ptr readonly captures(none) %arg.dims, ptr readonly captures(none) %arg.mech, ptr readonly captures(none) %arg.w_r, ptr readonly captures(none) %arg.job_f, ptr readonly captures(none) %arg.job_i, ptr readonly captures(none) %arg.f0, ptr readonly captures(none) %arg.rows_re, ptr readonly captures(none) %arg.rows_im, ptr readonly captures(none) %arg.plain, ptr readonly captures(none) %arg.trend, ptr readonly captures(none) %arg.dist, ptr readonly captures(none) %arg.noise, ptr captures(none) %arg.log_table, ptr captures(none) %arg.scratch, ptr captures(none) %arg.acc, ptr writeonly captures(none) %arg.crash_at, ptr writeonly captures(none) %arg.crash_peak) local_unnamed_addr #0 {
B0.else.if:
  %.55 = load i64, ptr %arg.dims, align 8
  %.56 = getelementptr i8, ptr %arg.dims, i64 8
  %.57 = load i64, ptr %.56, align 8
  %.58 = getelementptr i8, ptr %arg.dims, i64 16
  %.59 = load i64, ptr %.58, align 8
  %.62 = getelementptr i8, ptr %arg.dims, i64 32
  %.63 = load i64, ptr %.62, align 8
  %.118 = load double, ptr %arg.prm, align 8
  %.119 = getelementptr i8, ptr %arg.prm, i64 8
  %.120 = load double, ptr %.119, align 8
  %.121 = getelementptr i8, ptr %arg.prm, i64 16
  %.122 = load double, ptr %.121, align 8
  %.123 = getelementptr i8, ptr %arg.prm, i64 24
  %.124 = load double, ptr %.123, align 8
  %.125 = getelementptr i8, ptr %arg.prm, i64 32
  %.126 = load double, ptr %.125, align 8
  %.127 = getelementptr i8, ptr %arg.prm, i64 40
  %.128 = load double, ptr %.127, align 8
  %.183 = getelementptr i8, ptr %arg.prm, i64 48
  %.184 = load double, ptr %.183, align 8
  %.185 = getelementptr i8, ptr %arg.prm, i64 56
  %.186 = load double, ptr %.185, align 8
  %.187 = getelementptr i8, ptr %arg.prm, i64 64
  %.188 = load double, ptr %.187, align 8
  %.189 = getelementptr i8, ptr %arg.prm, i64 72
  %.190 = load double, ptr %.189, align 8
  %.191 = getelementptr i8, ptr %arg.prm, i64 80
  %.192 = load double, ptr %.191, align 8
  %.193 = getelementptr i8, ptr %arg.prm, i64 88
  %.194 = load double, ptr %.193, align 8
  %.195 = getelementptr i8, ptr %arg.prm, i64 96
  %.196 = load double, ptr %.195, align 8
  %.262 = add i64 %.55, 2
  %.263 = add i64 %.262, %.57
  %.269 = add i64 %.55, %.59
  %.270 = sub i64 0, %.269
  %.278.1 = and i64 %.270, -8
  %.312 = sub i64 0, %.278.1
  %.327 = add i64 %.263, 2
  %.333 = sub i64 %.327, %.278.1
  %.339 = sub i64 %.333, %.278.1
  %.4251078.not = icmp slt i64 %.63, 1
  br i1 %.4251078.not, label %common.ret, label %B472.endif.lr.ph

B472.endif.lr.ph:                                 ; preds = %B0.else.if
  %const = bitcast i64 9223372036854775804 to i64
  %arg.scratch109 = ptrtoint ptr %arg.scratch to i64
  %arg.f0110 = ptrtoint ptr %arg.f0 to i64
  %arg.scratch147 = ptrtoint ptr %arg.scratch to i64
  %arg.f0148 = ptrtoint ptr %arg.f0 to i64
  %.64 = getelementptr i8, ptr %arg.dims, i64 40
  %.65 = load i64, ptr %.64, align 8
  %.60 = getelementptr i8, ptr %arg.dims, i64 24
  %.61 = load i64, ptr %.60, align 8
  %0 = tail call i64 @llvm.smax.i64(i64 %.57, i64 -2)
  %storemerge707 = add i64 %0, 2
  %invariant.gep = getelementptr double, ptr %arg.f0, i64 %.55
  %1 = getelementptr double, ptr %arg.scratch, i64 %.262
  %.1446 = fneg double %.186
  %storemerge711 = lshr exact i64 %.312, 3
  %.1735 = icmp slt i64 %.55, -1
  %..320 = select i1 %.1735, i64 0, i64 %.262
  %.1987 = add nsw i64 %.57, 1
  %2 = tail call i64 @llvm.smax.i64(i64 %.57, i64 -1)
  %storemerge712 = add i64 %2, 1
  %const_mat546 = add i64 %const, 3
  %3 = getelementptr double, ptr %arg.scratch, i64 %.327
  %4 = getelementptr double, ptr %3, i64 %.55
  %5 = getelementptr double, ptr %arg.scratch, i64 %.333
  %.3210 = fneg double %.188
  %6 = mul i64 %.55, -8
  %7 = shl i64 %.270, 3
  %8 = and i64 %7, -64
  %9 = sub i64 %6, %8
  %10 = add i64 %.57, %.55
  %11 = shl i64 %10, 3
  %12 = add i64 %arg.scratch109, 16
  %13 = sub i64 %12, %arg.f0110
  %14 = mul i64 %.263, -8
  %15 = add i64 %0, 3
  %smin = tail call i64 @llvm.smin.i64(i64 %storemerge707, i64 1)
  %16 = sub i64 %15, %smin
  %17 = sub i64 %arg.scratch147, %arg.f0148
  %18 = mul i64 %.263, -8
  %const_mat = add i64 %const, -12
  %n.vec158 = and i64 %.55, %const_mat
  %n.vec174 = and i64 %.55, %const
  %n.vec120 = and i64 %16, -16
  %ind.end145 = sub i64 %storemerge707, %n.vec120
  %n.vec136 = and i64 %16, -4
  %19 = sub i64 %storemerge707, %n.vec136
  %20 = insertelement <2 x double> poison, double %.194, i64 0
  %21 = shufflevector <2 x double> %20, <2 x double> poison, <2 x i32> zeroinitializer
  %xtraiter199 = and i64 %..320, 3
  %unroll_iter = and i64 %..320, %const
  %n.vec73 = and i64 %storemerge712, -16
  %ind.end = and i64 %storemerge712, 15
  %ind.end107 = sub i64 %.1987, %n.vec73
  %n.vec96 = and i64 %storemerge712, -4
  %22 = and i64 %storemerge712, 3
  %23 = sub i64 %.1987, %n.vec96
  %min.iters.check43 = icmp ult i64 %.55, 4
  %24 = add i64 %11, 159
  %diff.check41 = icmp ult i64 %24, 128
  %or.cond184 = select i1 %min.iters.check43, i1 true, i1 %diff.check41
  %const_mat545 = add i64 %const, -12
  %n.vec48 = and i64 %.55, %const_mat545
  %n.vec59 = and i64 %.55, %const
  %min.iters.check = icmp ult i64 %.61, 4
  %diff.check = icmp ult i64 %9, 32
  %or.cond185 = select i1 %min.iters.check, i1 true, i1 %diff.check
  %n.vec = and i64 %.61, %const
  %xtraiter212 = and i64 %.61, 3
  %scevgep247 = getelementptr i8, ptr %arg.f0, i64 96
  %25 = shl i64 %.263, 3
  %scevgep281 = getelementptr i8, ptr %arg.f0, i64 32
  %26 = shl i64 %.55, 3
  %27 = add i64 %26, 112
  %scevgep299 = getelementptr i8, ptr %arg.scratch, i64 %27
  %28 = add i64 %26, 96
  %scevgep307 = getelementptr i8, ptr %arg.f0, i64 %28
  %29 = add i64 %.57, %.55
  %30 = shl i64 %29, 3
  %31 = add i64 %30, 40
  %32 = lshr i64 %.270, 3
  %33 = shl i64 %32, 7
  %34 = sub i64 %31, %33
  %scevgep332 = getelementptr i8, ptr %arg.scratch, i64 %34
  %35 = mul i64 %32, 192
  %36 = sub i64 32, %35
  %37 = mul i64 %32, -256
  %38 = sub i64 32, %33
  %39 = shl i64 %32, 6
  %40 = sub i64 32, %39
  %41 = mul i64 %32, -64
  %42 = lshr i64 %storemerge712, 4
  %43 = mul nsw i64 %42, -16
  %44 = shl i64 %.57, 3
  %45 = add i64 %44, %26
  %scevgep368 = getelementptr i8, ptr %arg.scratch, i64 %45
  %46 = lshr i64 %storemerge712, 2
  %47 = mul nsw i64 %46, -4
  %scevgep386 = getelementptr i8, ptr %arg.scratch, i64 %30
  %48 = add i64 %26, 16
  %scevgep392 = getelementptr i8, ptr %arg.scratch, i64 %48
  %49 = add i64 %30, 128
  %scevgep405 = getelementptr i8, ptr %arg.scratch, i64 %49
  %50 = lshr i64 %.55, 2
  %51 = trunc i64 %50 to i61
  %52 = zext i61 %51 to i64
  %53 = mul nsw i64 %52, -4
  %54 = add i64 %30, 88
  %scevgep441 = getelementptr i8, ptr %arg.scratch, i64 %54
  %55 = add i64 %.59, -1
  %56 = sub i64 %54, %39
  %scevgep464 = getelementptr i8, ptr %arg.scratch, i64 %56
  %57 = shl i64 %.55, 4
  %58 = shl i64 %.57, 3
  %59 = add i64 %57, %58
  %60 = add i64 %59, 88
  %scevgep480 = getelementptr i8, ptr %arg.scratch, i64 %60
  %61 = add i64 %30, 56
  %62 = sub i64 %61, %39
  %scevgep496 = getelementptr i8, ptr %arg.scratch, i64 %62
  %scevgep512 = getelementptr i8, ptr %arg.rows_im, i64 24
  %63 = shl i64 %.59, 3
  %scevgep522 = getelementptr i8, ptr %arg.rows_re, i64 24
  %64 = add i64 %30, 32
  %65 = sub i64 %64, %39
  %scevgep542 = getelementptr i8, ptr %arg.scratch, i64 %65
  br label %B472.endif

B812:                                             ; preds = %B812.preheader239, %B812
  %.636731733 = phi i64 [ %.643.7, %B812 ], [ %.636731733.unr, %B812.preheader239 ]
  %66 = shl i64 %.636731733, 3
  %scevgep285 = getelementptr i8, ptr %lsr.iv282, i64 %66
  %scevgep286 = getelementptr i8, ptr %scevgep285, i64 -32
  %.674 = load double, ptr %scevgep286, align 8
  %67 = shl i64 %.636731733, 3
  %sunkaddr = mul i64 %.636731733, 8
  %sunkaddr547 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr
  store double %.674, ptr %sunkaddr547, align 8
  %scevgep289 = getelementptr i8, ptr %lsr.iv282, i64 %67
  %scevgep290 = getelementptr i8, ptr %scevgep289, i64 -24
  %.674.1 = load double, ptr %scevgep290, align 8
  %68 = shl i64 %.636731733, 3
  %sunkaddr548 = mul i64 %.636731733, 8
  %sunkaddr549 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr548
  %sunkaddr550 = getelementptr i8, ptr %sunkaddr549, i64 8
  store double %.674.1, ptr %sunkaddr550, align 8
  %scevgep291 = getelementptr i8, ptr %lsr.iv282, i64 %68
  %scevgep292 = getelementptr i8, ptr %scevgep291, i64 -16
  %.674.2 = load double, ptr %scevgep292, align 8
  %69 = shl i64 %.636731733, 3
  %sunkaddr551 = mul i64 %.636731733, 8
  %sunkaddr552 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr551
  %sunkaddr553 = getelementptr i8, ptr %sunkaddr552, i64 16
  store double %.674.2, ptr %sunkaddr553, align 8
  %scevgep293 = getelementptr i8, ptr %lsr.iv282, i64 %69
  %scevgep294 = getelementptr i8, ptr %scevgep293, i64 -8
  %.674.3 = load double, ptr %scevgep294, align 8
  %70 = shl i64 %.636731733, 3
  %sunkaddr554 = mul i64 %.636731733, 8
  %sunkaddr555 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr554
  %sunkaddr556 = getelementptr i8, ptr %sunkaddr555, i64 24
  store double %.674.3, ptr %sunkaddr556, align 8
  %scevgep284 = getelementptr i8, ptr %lsr.iv282, i64 %70
  %.674.4 = load double, ptr %scevgep284, align 8
  %71 = shl i64 %.636731733, 3
  %sunkaddr557 = mul i64 %.636731733, 8
  %sunkaddr558 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr557
  %sunkaddr559 = getelementptr i8, ptr %sunkaddr558, i64 32
  store double %.674.4, ptr %sunkaddr559, align 8
  %scevgep297 = getelementptr i8, ptr %lsr.iv282, i64 %71
  %scevgep298 = getelementptr i8, ptr %scevgep297, i64 8
  %.674.5 = load double, ptr %scevgep298, align 8
  %72 = shl i64 %.636731733, 3
  %sunkaddr560 = mul i64 %.636731733, 8
  %sunkaddr561 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr560
  %sunkaddr562 = getelementptr i8, ptr %sunkaddr561, i64 40
  store double %.674.5, ptr %sunkaddr562, align 8
  %scevgep295 = getelementptr i8, ptr %lsr.iv282, i64 %72
  %scevgep296 = getelementptr i8, ptr %scevgep295, i64 16
  %.674.6 = load double, ptr %scevgep296, align 8
  %73 = shl i64 %.636731733, 3
  %sunkaddr563 = mul i64 %.636731733, 8
  %sunkaddr564 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr563
  %sunkaddr565 = getelementptr i8, ptr %sunkaddr564, i64 48
  store double %.674.6, ptr %sunkaddr565, align 8
  %.643.7 = add nuw nsw i64 %.636731733, 8
  %scevgep287 = getelementptr i8, ptr %lsr.iv282, i64 %73
  %scevgep288 = getelementptr i8, ptr %scevgep287, i64 24
  %.674.7 = load double, ptr %scevgep288, align 8
  %sunkaddr566 = mul i64 %.636731733, 8
  %sunkaddr567 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr566
  %sunkaddr568 = getelementptr i8, ptr %sunkaddr567, i64 56
  store double %.674.7, ptr %sunkaddr568, align 8
  %exitcond.not.7 = icmp eq i64 %.55, %.643.7
  br i1 %exitcond.not.7, label %B856.endif, label %B812, !llvm.loop !0

B894:                                             ; preds = %B894.preheader, %B894
  %lsr.iv324 = phi i64 [ %278, %B894.preheader ], [ %lsr.iv.next325, %B894 ]
  %lsr.iv321 = phi i64 [ %276, %B894.preheader ], [ %lsr.iv.next322, %B894 ]
  %scevgep329 = getelementptr i8, ptr %lsr.iv327, i64 %lsr.iv324
  %.812 = load double, ptr %scevgep329, align 8
  %sunkaddr569 = getelementptr i8, ptr %arg.scratch, i64 %lsr.iv324
  %sunkaddr570 = getelementptr i8, ptr %sunkaddr569, i64 16
  store double %.812, ptr %sunkaddr570, align 8
  %lsr.iv.next322 = add i64 %lsr.iv321, -1
  %lsr.iv.next325 = add i64 %lsr.iv324, 8
  %.766 = icmp sgt i64 %lsr.iv.next322, 1
  br i1 %.766, label %B894, label %B944.endif, !llvm.loop !2

B1002:                                            ; preds = %B1002.lr.ph, %B4008
  %sig_end.2.1950 = phi i64 [ 0, %B1002.lr.ph ], [ %sig_end.3.2, %B4008 ]
  %sig_start.3.1949 = phi i64 [ 0, %B1002.lr.ph ], [ %sig_start.2.2, %B4008 ]
  %kb.4.1948 = phi i64 [ 0, %B1002.lr.ph ], [ %kb.5.2, %B4008 ]
  %b.3.1947 = phi i64 [ 0, %B1002.lr.ph ], [ %b.4.2, %B4008 ]
  %nv.2.1946 = phi double [ 0.000000e+00, %B1002.lr.ph ], [ %.3184, %B4008 ]
  %v.2.1945 = phi double [ %.194, %B1002.lr.ph ], [ %"$phi4124.2.2.2", %B4008 ]
  %s.2.1944 = phi double [ %.470, %B1002.lr.ph ], [ %.1499, %B4008 ]
  %.935836941 = phi i64 [ 0, %B1002.lr.ph ], [ %.942, %B4008 ]
  %.942 = add nuw nsw i64 %.935836941, 1
  %.982 = icmp eq i64 %.935836941, %sig_end.2.1950
  br i1 %.982, label %B1016.endif.endif, label %B1294

B1102:                                            ; preds = %B1102.preheader, %B1216.1
  %lsr.iv334 = phi ptr [ %scevgep333, %B1102.preheader ], [ %scevgep335, %B1216.1 ]
  %lsr.iv330 = phi i64 [ %281, %B1102.preheader ], [ %lsr.iv.next331, %B1216.1 ]
  %.1121744746 = phi i64 [ %77, %B1216.1 ], [ %.1121744746.unr, %B1102.preheader ]
  %74 = icmp sgt i64 %.518, 1
  %.1177 = icmp slt i64 %.1121744746, %.518
  %or.cond = select i1 %74, i1 %.1177, i1 false
  %.1180 = sitofp i64 %.1121744746 to double
  br i1 %or.cond, label %B1132, label %B1216

B1132:                                            ; preds = %B1102
  %.1181 = fmul double %.1180, 0x400921FB54442D18
  %.1187 = fdiv double %.1181, %.1183
  %.1188 = tail call double @llvm.cos.f64(double %.1187)
  %.1189 = fsub double 1.000000e+00, %.1188
  %.1190 = fmul double %.1189, 5.000000e-01
  br label %B1216

B1216:                                            ; preds = %B1102, %B1132
  %env.2.4 = phi double [ %.1190, %B1132 ], [ 1.000000e+00, %B1102 ]
  %75 = icmp sgt i64 %.518, 1
  %.1198 = fmul double %.479, %env.2.4
  %.1204 = fmul double %.488, %.1180
  %.1205 = tail call double @llvm.sin.f64(double %.1204)
  %.1206 = fmul double %.1205, %.1198
  %scevgep336 = getelementptr i8, ptr %lsr.iv334, i64 -8
  store double %.1206, ptr %scevgep336, align 8
  %76 = add i64 %.1121744746, 1
  %.1177.1 = icmp slt i64 %76, %.518
  %or.cond.1 = select i1 %75, i1 %.1177.1, i1 false
  %.1180.1 = sitofp i64 %76 to double
  br i1 %or.cond.1, label %B1132.1, label %B1216.1

B1132.1:                                          ; preds = %B1216
  %.1181.1 = fmul double %.1180.1, 0x400921FB54442D18
  %.1187.1 = fdiv double %.1181.1, %.1183
  %.1188.1 = tail call double @llvm.cos.f64(double %.1187.1)
  %.1189.1 = fsub double 1.000000e+00, %.1188.1
  %.1190.1 = fmul double %.1189.1, 5.000000e-01
  br label %B1216.1

B1216.1:                                          ; preds = %B1132.1, %B1216
  %env.2.4.1 = phi double [ %.1190.1, %B1132.1 ], [ 1.000000e+00, %B1216 ]
  %.1198.1 = fmul double %.479, %env.2.4.1
  %.1204.1 = fmul double %.488, %.1180.1
  %.1205.1 = tail call double @llvm.sin.f64(double %.1204.1)
  %.1206.1 = fmul double %.1205.1, %.1198.1
  store double %.1206.1, ptr %lsr.iv334, align 8
  %lsr.iv.next331 = add i64 %lsr.iv330, -2
  %scevgep335 = getelementptr i8, ptr %lsr.iv334, i64 16
  %.1115.1 = icmp sgt i64 %lsr.iv.next331, 2
  %77 = add i64 %76, 1
  br i1 %.1115.1, label %B1102, label %B1294

B1294:                                            ; preds = %B1102.prol.loopexit, %B1016.endif.endif, %B1216.1, %B1002
  %sig_start.2.2 = phi i64 [ %sig_start.3.1949, %B1002 ], [ %sig_end.2.1950, %B1216.1 ], [ %sig_end.2.1950, %B1016.endif.endif ], [ %sig_end.2.1950, %B1102.prol.loopexit ]
  %sig_end.3.2 = phi i64 [ %sig_end.2.1950, %B1002 ], [ %.13.i, %B1216.1 ], [ %.13.i, %B1016.endif.endif ], [ %.13.i, %B1102.prol.loopexit ]
  %78 = icmp eq i64 %.510, 0
  %79 = icmp eq i64 %.65, 0
  %.1228 = add nsw i64 %.935836941, %.339
  %.1230 = sub i64 %.1228, %sig_start.2.2
  %.1232 = getelementptr double, ptr %arg.scratch, i64 %.1230
  %.1233 = load double, ptr %.1232, align 8
  %.1241 = fadd double %.192, %.1233
  %spec.select = select i1 %78, double %.192, double %.1241
  %spec.select705 = select i1 %78, double %.1233, double 0.000000e+00
  %.1390 = fmul double %.120, %v.2.1945
  br i1 %79, label %B1556, label %B1438.endif

B1498:                                            ; preds = %B1438.endif
  %.1363 = tail call double @llvm.log.f64(double %"$phi1438.2.2.2")
  %.1367 = fadd double %.122, %.1363
  %sunkaddr571 = mul i64 %.5.i, 8
  %sunkaddr572 = getelementptr i8, ptr %arg.log_table, i64 %sunkaddr571
  store double %.1367, ptr %sunkaddr572, align 8
  br label %B1628

B1556:                                            ; preds = %B1294
  %.1395 = fcmp ogt double %.1390, 1.000000e+00
  %"$phi1606.4.2.3" = select i1 %.1395, double %.1390, double 1.000000e+00
  %.1413 = tail call double @llvm.log.f64(double %"$phi1606.4.2.3")
  %.1419 = fadd double %.122, %.1413
  br label %B1628

B1628:                                            ; preds = %B1498, %B1438.endif, %B1556
  %y.4.2 = phi double [ %.1419, %B1556 ], [ %.1356, %B1438.endif ], [ %.1367, %B1498 ]
  %80 = icmp sgt i64 %.57, 0
  %.1425 = fsub double %spec.select, %y.4.2
  %.1433 = fmul double %.128, %.1425
  %.1435 = fadd double %s.2.1944, %.1433
  %.1437 = fmul double %.126, %.1435
  %.1439 = fadd double %spec.select705, %.1437
  %.1448 = fcmp ogt double %.1439, %.1446
  %"$phi1700.2.2.2" = select i1 %.1448, double %.1439, double %.1446
  %.1472 = fcmp olt double %"$phi1700.2.2.2", %.186
  %"$phi1720.2.2.2" = select i1 %.1472, double %"$phi1700.2.2.2", double %.186
  %.1495 = fmul double %.184, %.1425
  %.1499 = fadd double %s.2.1944, %.1495
  store double %"$phi1720.2.2.2", ptr %1, align 8
  br i1 %80, label %B1760, label %B1784.endif

B1760:                                            ; preds = %B1628
  %sunkaddr573 = mul i64 %.263, 8
  %sunkaddr574 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr573
  %.1518 = load double, ptr %sunkaddr574, align 8
  br label %B1784.endif

B1962:                                            ; preds = %B1962.preheader234, %B1962
  %lsr.iv347 = phi ptr [ %lsr.iv345, %B1962.preheader234 ], [ %scevgep348, %B1962 ]
  %.1783752754 = phi i64 [ %.1790.3, %B1962 ], [ 0, %B1962.preheader234 ]
  %81 = phi <4 x double> [ %111, %B1962 ], [ zeroinitializer, %B1962.preheader234 ]
  %82 = phi <4 x double> [ %114, %B1962 ], [ zeroinitializer, %B1962.preheader234 ]
  %sunkaddr575 = mul i64 %.1783752754, 8
  %sunkaddr576 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr575
  %.1819 = load double, ptr %sunkaddr576, align 8
  %83 = load <4 x double>, ptr %lsr.iv347, align 8
  %84 = insertelement <4 x double> poison, double %.1819, i64 0
  %85 = shufflevector <4 x double> %84, <4 x double> poison, <4 x i32> zeroinitializer
  %86 = fmul <4 x double> %85, %83
  %87 = fadd <4 x double> %81, %86
  %scevgep358 = getelementptr i8, ptr %lsr.iv347, i64 32
  %88 = load <4 x double>, ptr %scevgep358, align 8
  %89 = fmul <4 x double> %85, %88
  %90 = fadd <4 x double> %82, %89
  %sunkaddr577 = mul i64 %.1783752754, 8
  %sunkaddr578 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr577
  %sunkaddr579 = getelementptr i8, ptr %sunkaddr578, i64 8
  %.1819.1 = load double, ptr %sunkaddr579, align 8
  %scevgep356 = getelementptr i8, ptr %lsr.iv347, i64 %40
  %scevgep357 = getelementptr i8, ptr %scevgep356, i64 -32
  %91 = load <4 x double>, ptr %scevgep357, align 8
  %92 = insertelement <4 x double> poison, double %.1819.1, i64 0
  %93 = shufflevector <4 x double> %92, <4 x double> poison, <4 x i32> zeroinitializer
  %94 = fmul <4 x double> %93, %91
  %95 = fadd <4 x double> %87, %94
  %scevgep355 = getelementptr i8, ptr %lsr.iv347, i64 %40
  %96 = load <4 x double>, ptr %scevgep355, align 8
  %97 = fmul <4 x double> %93, %96
  %98 = fadd <4 x double> %90, %97
  %sunkaddr580 = mul i64 %.1783752754, 8
  %sunkaddr581 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr580
  %sunkaddr582 = getelementptr i8, ptr %sunkaddr581, i64 16
  %.1819.2 = load double, ptr %sunkaddr582, align 8
  %scevgep353 = getelementptr i8, ptr %lsr.iv347, i64 %38
  %scevgep354 = getelementptr i8, ptr %scevgep353, i64 -32
  %99 = load <4 x double>, ptr %scevgep354, align 8
  %100 = insertelement <4 x double> poison, double %.1819.2, i64 0
  %101 = shufflevector <4 x double> %100, <4 x double> poison, <4 x i32> zeroinitializer
  %102 = fmul <4 x double> %101, %99
  %103 = fadd <4 x double> %95, %102
  %scevgep352 = getelementptr i8, ptr %lsr.iv347, i64 %38
  %104 = load <4 x double>, ptr %scevgep352, align 8
  %105 = fmul <4 x double> %101, %104
  %106 = fadd <4 x double> %98, %105
  %.1790.3 = add nuw nsw i64 %.1783752754, 4
  %sunkaddr583 = mul i64 %.1783752754, 8
  %sunkaddr584 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr583
  %sunkaddr585 = getelementptr i8, ptr %sunkaddr584, i64 24
  %.1819.3 = load double, ptr %sunkaddr585, align 8
  %scevgep350 = getelementptr i8, ptr %lsr.iv347, i64 %36
  %scevgep351 = getelementptr i8, ptr %scevgep350, i64 -32
  %107 = load <4 x double>, ptr %scevgep351, align 8
  %108 = insertelement <4 x double> poison, double %.1819.3, i64 0
  %109 = shufflevector <4 x double> %108, <4 x double> poison, <4 x i32> zeroinitializer
  %110 = fmul <4 x double> %109, %107
  %111 = fadd <4 x double> %103, %110
  %scevgep349 = getelementptr i8, ptr %lsr.iv347, i64 %36
  %112 = load <4 x double>, ptr %scevgep349, align 8
  %113 = fmul <4 x double> %109, %112
  %114 = fadd <4 x double> %106, %113
  %scevgep348 = getelementptr i8, ptr %lsr.iv347, i64 %37
  %niter.ncmp.3 = icmp eq i64 %unroll_iter, %.1790.3
  br i1 %niter.ncmp.3, label %B2270.loopexit.unr-lcssa, label %B1962

B2270.loopexit.unr-lcssa:                         ; preds = %B1962
  %115 = icmp eq i64 %xtraiter199, 0
  br i1 %115, label %B2270, label %B1962.epil.preheader

B1962.epil.preheader:                             ; preds = %B2270.loopexit.unr-lcssa, %B1962.preheader
  %.1783752754.epil.init = phi i64 [ 0, %B1962.preheader ], [ %.1790.3, %B2270.loopexit.unr-lcssa ]
  %.epil.init = phi <4 x double> [ zeroinitializer, %B1962.preheader ], [ %111, %B2270.loopexit.unr-lcssa ]
  %.epil.init201 = phi <4 x double> [ zeroinitializer, %B1962.preheader ], [ %114, %B2270.loopexit.unr-lcssa ]
  %116 = mul i64 %41, %.1783752754.epil.init
  %117 = shl i64 %.1783752754.epil.init, 3
  %scevgep364 = getelementptr i8, ptr %arg.scratch, i64 %117
  br label %B1962.epil

B1962.epil:                                       ; preds = %B1962.epil, %B1962.epil.preheader
  %lsr.iv359 = phi i64 [ %lsr.iv.next360, %B1962.epil ], [ %116, %B1962.epil.preheader ]
  %118 = phi <4 x double> [ %125, %B1962.epil ], [ %.epil.init, %B1962.epil.preheader ]
  %119 = phi <4 x double> [ %128, %B1962.epil ], [ %.epil.init201, %B1962.epil.preheader ]
  %epil.iter = phi i64 [ %epil.iter.next, %B1962.epil ], [ 0, %B1962.epil.preheader ]
  %120 = shl nuw nsw i64 %epil.iter, 3
  %scevgep365 = getelementptr i8, ptr %scevgep364, i64 %120
  %.1819.epil = load double, ptr %scevgep365, align 8
  %scevgep363 = getelementptr i8, ptr %lsr.iv345, i64 %lsr.iv359
  %121 = load <4 x double>, ptr %scevgep363, align 8
  %122 = insertelement <4 x double> poison, double %.1819.epil, i64 0
  %123 = shufflevector <4 x double> %122, <4 x double> poison, <4 x i32> zeroinitializer
  %124 = fmul <4 x double> %123, %121
  %125 = fadd <4 x double> %118, %124
  %scevgep361 = getelementptr i8, ptr %lsr.iv345, i64 %lsr.iv359
  %scevgep362 = getelementptr i8, ptr %scevgep361, i64 32
  %126 = load <4 x double>, ptr %scevgep362, align 8
  %127 = fmul <4 x double> %123, %126
  %128 = fadd <4 x double> %119, %127
  %epil.iter.next = add i64 %epil.iter, 1
  %lsr.iv.next360 = sub i64 %lsr.iv359, %39
  %epil.iter.cmp.not = icmp eq i64 %xtraiter199, %epil.iter.next
  br i1 %epil.iter.cmp.not, label %B2270, label %B1962.epil, !llvm.loop !3

B2270:                                            ; preds = %B1962.epil, %B2270.loopexit.unr-lcssa, %B1890.endif
  %129 = phi <4 x double> [ zeroinitializer, %B1890.endif ], [ %111, %B2270.loopexit.unr-lcssa ], [ %125, %B1962.epil ]
  %130 = phi <4 x double> [ zeroinitializer, %B1890.endif ], [ %114, %B2270.loopexit.unr-lcssa ], [ %128, %B1962.epil ]
  %gep1307 = getelementptr double, ptr %3, i64 %.1637775781
  store <4 x double> %129, ptr %gep1307, align 8
  %.1945 = getelementptr i8, ptr %gep1307, i64 32
  store <4 x double> %130, ptr %.1945, align 8
  %scevgep346 = getelementptr i8, ptr %lsr.iv345, i64 64
  %.1631 = icmp sgt i64 %.1630774782, 1
  br i1 %.1631, label %B1890.endif, label %B2444.endif

B2486:                                            ; preds = %B2486.preheader, %B2486
  %lsr.iv394 = phi ptr [ %scevgep393, %B2486.preheader ], [ %scevgep395, %B2486 ]
  %lsr.iv390 = phi i64 [ %308, %B2486.preheader ], [ %lsr.iv.next391, %B2486 ]
  %scevgep396 = getelementptr i8, ptr %lsr.iv394, i64 -8
  %.2110 = load double, ptr %scevgep396, align 8
  store double %.2110, ptr %lsr.iv394, align 8
  %lsr.iv.next391 = add nsw i64 %lsr.iv390, -1
  %scevgep395 = getelementptr i8, ptr %lsr.iv394, i64 -8
  %.2067 = icmp samesign ugt i64 %lsr.iv.next391, 1
  br i1 %.2067, label %B2486, label %B2530.endif, !llvm.loop !5

B2562:                                            ; preds = %B2562.preheader237, %B2562
  %.2207795797 = phi i64 [ %.2214.7, %B2562 ], [ %.2207795797.unr, %B2562.preheader237 ]
  %131 = shl i64 %.2207795797, 3
  %scevgep453 = getelementptr i8, ptr %scevgep441, i64 %131
  %scevgep454 = getelementptr i8, ptr %scevgep453, i64 -56
  %.2243 = load double, ptr %scevgep454, align 8
  %132 = shl i64 %.2207795797, 3
  %sunkaddr586 = mul i64 %.2207795797, 8
  %sunkaddr587 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr586
  store double %.2243, ptr %sunkaddr587, align 8
  %scevgep455 = getelementptr i8, ptr %scevgep441, i64 %132
  %scevgep456 = getelementptr i8, ptr %scevgep455, i64 -48
  %.2243.1 = load double, ptr %scevgep456, align 8
  %133 = shl i64 %.2207795797, 3
  %sunkaddr588 = mul i64 %.2207795797, 8
  %sunkaddr589 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr588
  %sunkaddr590 = getelementptr i8, ptr %sunkaddr589, i64 8
  store double %.2243.1, ptr %sunkaddr590, align 8
  %scevgep451 = getelementptr i8, ptr %scevgep441, i64 %133
  %scevgep452 = getelementptr i8, ptr %scevgep451, i64 -40
  %.2243.2 = load double, ptr %scevgep452, align 8
  %134 = shl i64 %.2207795797, 3
  %sunkaddr591 = mul i64 %.2207795797, 8
  %sunkaddr592 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr591
  %sunkaddr593 = getelementptr i8, ptr %sunkaddr592, i64 16
  store double %.2243.2, ptr %sunkaddr593, align 8
  %scevgep449 = getelementptr i8, ptr %scevgep441, i64 %134
  %scevgep450 = getelementptr i8, ptr %scevgep449, i64 -32
  %.2243.3 = load double, ptr %scevgep450, align 8
  %135 = shl i64 %.2207795797, 3
  %sunkaddr594 = mul i64 %.2207795797, 8
  %sunkaddr595 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr594
  %sunkaddr596 = getelementptr i8, ptr %sunkaddr595, i64 24
  store double %.2243.3, ptr %sunkaddr596, align 8
  %scevgep447 = getelementptr i8, ptr %scevgep441, i64 %135
  %scevgep448 = getelementptr i8, ptr %scevgep447, i64 -24
  %.2243.4 = load double, ptr %scevgep448, align 8
  %136 = shl i64 %.2207795797, 3
  %sunkaddr597 = mul i64 %.2207795797, 8
  %sunkaddr598 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr597
  %sunkaddr599 = getelementptr i8, ptr %sunkaddr598, i64 32
  store double %.2243.4, ptr %sunkaddr599, align 8
  %scevgep445 = getelementptr i8, ptr %scevgep441, i64 %136
  %scevgep446 = getelementptr i8, ptr %scevgep445, i64 -16
  %.2243.5 = load double, ptr %scevgep446, align 8
  %137 = shl i64 %.2207795797, 3
  %sunkaddr600 = mul i64 %.2207795797, 8
  %sunkaddr601 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr600
  %sunkaddr602 = getelementptr i8, ptr %sunkaddr601, i64 40
  store double %.2243.5, ptr %sunkaddr602, align 8
  %scevgep443 = getelementptr i8, ptr %scevgep441, i64 %137
  %scevgep444 = getelementptr i8, ptr %scevgep443, i64 -8
  %.2243.6 = load double, ptr %scevgep444, align 8
  %138 = shl i64 %.2207795797, 3
  %sunkaddr603 = mul i64 %.2207795797, 8
  %sunkaddr604 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr603
  %sunkaddr605 = getelementptr i8, ptr %sunkaddr604, i64 48
  store double %.2243.6, ptr %sunkaddr605, align 8
  %.2214.7 = add nuw nsw i64 %.2207795797, 8
  %scevgep442 = getelementptr i8, ptr %scevgep441, i64 %138
  %.2243.7 = load double, ptr %scevgep442, align 8
  %sunkaddr606 = mul i64 %.2207795797, 8
  %sunkaddr607 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr606
  %sunkaddr608 = getelementptr i8, ptr %sunkaddr607, i64 56
  store double %.2243.7, ptr %sunkaddr608, align 8
  %exitcond1290.not.7 = icmp eq i64 %.55, %.2214.7
  br i1 %exitcond1290.not.7, label %B2600.endif, label %B2562, !llvm.loop !7

B2684:                                            ; preds = %B2684.outer, %B2738
  %log_peak.2.2806 = phi double [ %log_peak.3.3, %B2738 ], [ %log_peak.2.2806.ph, %B2684.outer ]
  %.2356802804 = phi i64 [ %.2363, %B2738 ], [ %.2356802804.ph, %B2684.outer ]
  %.2363 = add i64 %.2356802804, 1
  %139 = shl i64 %.2356802804, 3
  %scevgep457 = getelementptr i8, ptr %4, i64 %139
  %.2394 = load double, ptr %scevgep457, align 8
  %.2396 = fadd double %.2259, %.2394
  %.2402 = fcmp uno double %.2396, 0.000000e+00
  br i1 %.2402, label %B4135.thread, label %B2738

B2738:                                            ; preds = %B2684
  %.2424 = fcmp ogt double %.2396, %log_peak.2.2806
  %log_peak.3.3 = select i1 %.2424, double %.2396, double %log_peak.2.2806
  %exitcond1291.not = icmp eq i64 %.59, %.2363
  br i1 %exitcond1291.not, label %B2756, label %B2684

B2756:                                            ; preds = %B2738
  br i1 %bad.2.2807.ph, label %B2812, label %B2760

B2760:                                            ; preds = %B2600.endif, %B2756
  %log_peak.2.2.lcssa1298 = phi double [ %log_peak.3.3, %B2756 ], [ 0xFFF0000000000000, %B2600.endif ]
  %.2455 = fcmp ugt double %log_peak.2.2.lcssa1298, %.190
  br i1 %.2455, label %B2812, label %B2826.endif

B2812:                                            ; preds = %B2760, %B2756, %B4135.thread
  %"$phi2812.2.2.1" = phi double [ 0x7FF8000000000000, %B4135.thread ], [ %log_peak.2.2.lcssa1298, %B2760 ], [ 0x7FF8000000000000, %B2756 ]
  %.2502 = getelementptr i64, ptr %arg.crash_at, i64 %.4319731095
  store i64 %.935836941, ptr %.2502, align 8
  %.2525 = getelementptr double, ptr %arg.crash_peak, i64 %.4319731095
  store double %"$phi2812.2.2.1", ptr %.2525, align 8
  br label %B4130

B2858:                                            ; preds = %B2858.preheader236, %B2858
  %.2622813815 = phi i64 [ %.2629.7, %B2858 ], [ %.2622813815.unr, %B2858.preheader236 ]
  %140 = shl i64 %.2622813815, 3
  %scevgep492 = getelementptr i8, ptr %scevgep480, i64 %140
  %scevgep493 = getelementptr i8, ptr %scevgep492, i64 -56
  %.2660 = load double, ptr %scevgep493, align 8
  %.2662 = fadd double %.2259, %.2660
  %.2663 = tail call double @llvm.exp.f64(double %.2662)
  %141 = shl i64 %.2622813815, 3
  %scevgep476 = getelementptr i8, ptr %scevgep464, i64 %141
  %scevgep477 = getelementptr i8, ptr %scevgep476, i64 -56
  store double %.2663, ptr %scevgep477, align 8
  %scevgep494 = getelementptr i8, ptr %scevgep480, i64 %141
  %scevgep495 = getelementptr i8, ptr %scevgep494, i64 -48
  %.2660.1 = load double, ptr %scevgep495, align 8
  %.2662.1 = fadd double %.2259, %.2660.1
  %.2663.1 = tail call double @llvm.exp.f64(double %.2662.1)
  %142 = shl i64 %.2622813815, 3
  %scevgep478 = getelementptr i8, ptr %scevgep464, i64 %142
  %scevgep479 = getelementptr i8, ptr %scevgep478, i64 -48
  store double %.2663.1, ptr %scevgep479, align 8
  %scevgep490 = getelementptr i8, ptr %scevgep480, i64 %142
  %scevgep491 = getelementptr i8, ptr %scevgep490, i64 -40
  %.2660.2 = load double, ptr %scevgep491, align 8
  %.2662.2 = fadd double %.2259, %.2660.2
  %.2663.2 = tail call double @llvm.exp.f64(double %.2662.2)
  %143 = shl i64 %.2622813815, 3
  %scevgep474 = getelementptr i8, ptr %scevgep464, i64 %143
  %scevgep475 = getelementptr i8, ptr %scevgep474, i64 -40
  store double %.2663.2, ptr %scevgep475, align 8
  %scevgep488 = getelementptr i8, ptr %scevgep480, i64 %143
  %scevgep489 = getelementptr i8, ptr %scevgep488, i64 -32
  %.2660.3 = load double, ptr %scevgep489, align 8
  %.2662.3 = fadd double %.2259, %.2660.3
  %.2663.3 = tail call double @llvm.exp.f64(double %.2662.3)
  %144 = shl i64 %.2622813815, 3
  %scevgep472 = getelementptr i8, ptr %scevgep464, i64 %144
  %scevgep473 = getelementptr i8, ptr %scevgep472, i64 -32
  store double %.2663.3, ptr %scevgep473, align 8
  %scevgep486 = getelementptr i8, ptr %scevgep480, i64 %144
  %scevgep487 = getelementptr i8, ptr %scevgep486, i64 -24
  %.2660.4 = load double, ptr %scevgep487, align 8
  %.2662.4 = fadd double %.2259, %.2660.4
  %.2663.4 = tail call double @llvm.exp.f64(double %.2662.4)
  %145 = shl i64 %.2622813815, 3
  %scevgep470 = getelementptr i8, ptr %scevgep464, i64 %145
  %scevgep471 = getelementptr i8, ptr %scevgep470, i64 -24
  store double %.2663.4, ptr %scevgep471, align 8
  %scevgep484 = getelementptr i8, ptr %scevgep480, i64 %145
  %scevgep485 = getelementptr i8, ptr %scevgep484, i64 -16
  %.2660.5 = load double, ptr %scevgep485, align 8
  %.2662.5 = fadd double %.2259, %.2660.5
  %.2663.5 = tail call double @llvm.exp.f64(double %.2662.5)
  %146 = shl i64 %.2622813815, 3
  %scevgep468 = getelementptr i8, ptr %scevgep464, i64 %146
  %scevgep469 = getelementptr i8, ptr %scevgep468, i64 -16
  store double %.2663.5, ptr %scevgep469, align 8
  %scevgep482 = getelementptr i8, ptr %scevgep480, i64 %146
  %scevgep483 = getelementptr i8, ptr %scevgep482, i64 -8
  %.2660.6 = load double, ptr %scevgep483, align 8
  %.2662.6 = fadd double %.2259, %.2660.6
  %.2663.6 = tail call double @llvm.exp.f64(double %.2662.6)
  %147 = shl i64 %.2622813815, 3
  %scevgep466 = getelementptr i8, ptr %scevgep464, i64 %147
  %scevgep467 = getelementptr i8, ptr %scevgep466, i64 -8
  store double %.2663.6, ptr %scevgep467, align 8
  %.2629.7 = add nuw nsw i64 %.2622813815, 8
  %scevgep481 = getelementptr i8, ptr %scevgep480, i64 %147
  %.2660.7 = load double, ptr %scevgep481, align 8
  %.2662.7 = fadd double %.2259, %.2660.7
  %.2663.7 = tail call double @llvm.exp.f64(double %.2662.7)
  %148 = shl i64 %.2622813815, 3
  %scevgep465 = getelementptr i8, ptr %scevgep464, i64 %148
  store double %.2663.7, ptr %scevgep465, align 8
  %exitcond1292.not.7 = icmp eq i64 %.61, %.2629.7
  br i1 %exitcond1292.not.7, label %B2988.preheader, label %B2858, !llvm.loop !8

B2988.preheader:                                  ; preds = %B2858, %B2858.prol.loopexit, %middle.block
  %149 = icmp ult i64 %.61, 4
  br i1 %149, label %B2988.epil.preheader, label %B2988.preheader235

B2988.preheader235:                               ; preds = %B2988.preheader
  br label %B2988

B2988:                                            ; preds = %B2988.preheader235, %B2988
  %acc_v.2.2824 = phi double [ %.2813.3, %B2988 ], [ 0.000000e+00, %B2988.preheader235 ]
  %.2771820822 = phi i64 [ %.2778.3, %B2988 ], [ 0, %B2988.preheader235 ]
  %150 = phi <2 x double> [ %186, %B2988 ], [ zeroinitializer, %B2988.preheader235 ]
  %151 = shl i64 %.2771820822, 3
  %scevgep502 = getelementptr i8, ptr %scevgep496, i64 %151
  %scevgep503 = getelementptr i8, ptr %scevgep502, i64 -24
  %.2807 = load double, ptr %scevgep503, align 8
  %sunkaddr609 = mul i64 %.2771820822, 8
  %sunkaddr610 = getelementptr i8, ptr %arg.w_r, i64 %sunkaddr609
  %.2810 = load double, ptr %sunkaddr610, align 8
  %.2811 = fmul double %.2807, %.2810
  %.2813 = fadd double %acc_v.2.2824, %.2811
  %152 = shl i64 %.2771820822, 3
  %scevgep530 = getelementptr i8, ptr %lsr.iv523, i64 %152
  %scevgep531 = getelementptr i8, ptr %scevgep530, i64 -24
  %.2822 = load double, ptr %scevgep531, align 8
  %153 = shl i64 %.2771820822, 3
  %scevgep520 = getelementptr i8, ptr %lsr.iv513, i64 %153
  %scevgep521 = getelementptr i8, ptr %scevgep520, i64 -24
  %.2834 = load double, ptr %scevgep521, align 8
  %154 = insertelement <2 x double> poison, double %.2807, i64 0
  %155 = shufflevector <2 x double> %154, <2 x double> poison, <2 x i32> zeroinitializer
  %156 = insertelement <2 x double> poison, double %.2822, i64 0
  %157 = insertelement <2 x double> %156, double %.2834, i64 1
  %158 = fmul <2 x double> %155, %157
  %159 = fadd <2 x double> %150, %158
  %160 = shl i64 %.2771820822, 3
  %scevgep500 = getelementptr i8, ptr %scevgep496, i64 %160
  %scevgep501 = getelementptr i8, ptr %scevgep500, i64 -16
  %.2807.1 = load double, ptr %scevgep501, align 8
  %sunkaddr611 = mul i64 %.2771820822, 8
  %sunkaddr612 = getelementptr i8, ptr %arg.w_r, i64 %sunkaddr611
  %sunkaddr613 = getelementptr i8, ptr %sunkaddr612, i64 8
  %.2810.1 = load double, ptr %sunkaddr613, align 8
  %.2811.1 = fmul double %.2807.1, %.2810.1
  %.2813.1 = fadd double %.2813, %.2811.1
  %161 = shl i64 %.2771820822, 3
  %scevgep528 = getelementptr i8, ptr %lsr.iv523, i64 %161
  %scevgep529 = getelementptr i8, ptr %scevgep528, i64 -16
  %.2822.1 = load double, ptr %scevgep529, align 8
  %162 = shl i64 %.2771820822, 3
  %scevgep518 = getelementptr i8, ptr %lsr.iv513, i64 %162
  %scevgep519 = getelementptr i8, ptr %scevgep518, i64 -16
  %.2834.1 = load double, ptr %scevgep519, align 8
  %163 = insertelement <2 x double> poison, double %.2807.1, i64 0
  %164 = shufflevector <2 x double> %163, <2 x double> poison, <2 x i32> zeroinitializer
  %165 = insertelement <2 x double> poison, double %.2822.1, i64 0
  %166 = insertelement <2 x double> %165, double %.2834.1, i64 1
  %167 = fmul <2 x double> %164, %166
  %168 = fadd <2 x double> %159, %167
  %169 = shl i64 %.2771820822, 3
  %scevgep498 = getelementptr i8, ptr %scevgep496, i64 %169
  %scevgep499 = getelementptr i8, ptr %scevgep498, i64 -8
  %.2807.2 = load double, ptr %scevgep499, align 8
  %sunkaddr614 = mul i64 %.2771820822, 8
  %sunkaddr615 = getelementptr i8, ptr %arg.w_r, i64 %sunkaddr614
  %sunkaddr616 = getelementptr i8, ptr %sunkaddr615, i64 16
  %.2810.2 = load double, ptr %sunkaddr616, align 8
  %.2811.2 = fmul double %.2807.2, %.2810.2
  %.2813.2 = fadd double %.2813.1, %.2811.2
  %170 = shl i64 %.2771820822, 3
  %scevgep526 = getelementptr i8, ptr %lsr.iv523, i64 %170
  %scevgep527 = getelementptr i8, ptr %scevgep526, i64 -8
  %.2822.2 = load double, ptr %scevgep527, align 8
  %171 = shl i64 %.2771820822, 3
  %scevgep516 = getelementptr i8, ptr %lsr.iv513, i64 %171
  %scevgep517 = getelementptr i8, ptr %scevgep516, i64 -8
  %.2834.2 = load double, ptr %scevgep517, align 8
  %172 = insertelement <2 x double> poison, double %.2807.2, i64 0
  %173 = shufflevector <2 x double> %172, <2 x double> poison, <2 x i32> zeroinitializer
  %174 = insertelement <2 x double> poison, double %.2822.2, i64 0
  %175 = insertelement <2 x double> %174, double %.2834.2, i64 1
  %176 = fmul <2 x double> %173, %175
  %177 = fadd <2 x double> %168, %176
  %.2778.3 = add nuw i64 %.2771820822, 4
  %178 = shl i64 %.2771820822, 3
  %scevgep497 = getelementptr i8, ptr %scevgep496, i64 %178
  %.2807.3 = load double, ptr %scevgep497, align 8
  %sunkaddr617 = mul i64 %.2771820822, 8
  %sunkaddr618 = getelementptr i8, ptr %arg.w_r, i64 %sunkaddr617
  %sunkaddr619 = getelementptr i8, ptr %sunkaddr618, i64 24
  %.2810.3 = load double, ptr %sunkaddr619, align 8
  %.2811.3 = fmul double %.2807.3, %.2810.3
  %.2813.3 = fadd double %.2813.2, %.2811.3
  %179 = shl i64 %.2771820822, 3
  %scevgep525 = getelementptr i8, ptr %lsr.iv523, i64 %179
  %.2822.3 = load double, ptr %scevgep525, align 8
  %180 = shl i64 %.2771820822, 3
  %scevgep515 = getelementptr i8, ptr %lsr.iv513, i64 %180
  %.2834.3 = load double, ptr %scevgep515, align 8
  %181 = insertelement <2 x double> poison, double %.2807.3, i64 0
  %182 = shufflevector <2 x double> %181, <2 x double> poison, <2 x i32> zeroinitializer
  %183 = insertelement <2 x double> poison, double %.2822.3, i64 0
  %184 = insertelement <2 x double> %183, double %.2834.3, i64 1
  %185 = fmul <2 x double> %182, %184
  %186 = fadd <2 x double> %177, %185
  %niter221.ncmp.3 = icmp eq i64 %n.vec, %.2778.3
  br i1 %niter221.ncmp.3, label %B3122.loopexit.unr-lcssa, label %B2988

B3122.loopexit.unr-lcssa:                         ; preds = %B2988
  %187 = icmp eq i64 %xtraiter212, 0
  br i1 %187, label %B3122, label %B2988.epil.preheader

B2988.epil.preheader:                             ; preds = %B3122.loopexit.unr-lcssa, %B2988.preheader
  %acc_v.2.2824.epil.init = phi double [ 0.000000e+00, %B2988.preheader ], [ %.2813.3, %B3122.loopexit.unr-lcssa ]
  %.2771820822.epil.init = phi i64 [ 0, %B2988.preheader ], [ %.2778.3, %B3122.loopexit.unr-lcssa ]
  %.epil.init215 = phi <2 x double> [ zeroinitializer, %B2988.preheader ], [ %186, %B3122.loopexit.unr-lcssa ]
  %188 = shl i64 %.2771820822.epil.init, 3
  %scevgep534 = getelementptr i8, ptr %lsr.iv532, i64 %188
  %scevgep538 = getelementptr i8, ptr %lsr.iv536, i64 %188
  %scevgep540 = getelementptr i8, ptr %arg.w_r, i64 %188
  %scevgep543 = getelementptr i8, ptr %scevgep542, i64 %188
  br label %B2988.epil

B2988.epil:                                       ; preds = %B2988.epil, %B2988.epil.preheader
  %acc_v.2.2824.epil = phi double [ %.2813.epil, %B2988.epil ], [ %acc_v.2.2824.epil.init, %B2988.epil.preheader ]
  %189 = phi <2 x double> [ %199, %B2988.epil ], [ %.epil.init215, %B2988.epil.preheader ]
  %epil.iter213 = phi i64 [ %epil.iter213.next, %B2988.epil ], [ 0, %B2988.epil.preheader ]
  %190 = shl nuw nsw i64 %epil.iter213, 3
  %scevgep544 = getelementptr i8, ptr %scevgep543, i64 %190
  %.2807.epil = load double, ptr %scevgep544, align 8
  %191 = shl nuw nsw i64 %epil.iter213, 3
  %scevgep541 = getelementptr i8, ptr %scevgep540, i64 %191
  %.2810.epil = load double, ptr %scevgep541, align 8
  %.2811.epil = fmul double %.2807.epil, %.2810.epil
  %.2813.epil = fadd double %acc_v.2.2824.epil, %.2811.epil
  %192 = shl nuw nsw i64 %epil.iter213, 3
  %scevgep539 = getelementptr i8, ptr %scevgep538, i64 %192
  %.2822.epil = load double, ptr %scevgep539, align 8
  %193 = shl nuw nsw i64 %epil.iter213, 3
  %scevgep535 = getelementptr i8, ptr %scevgep534, i64 %193
  %.2834.epil = load double, ptr %scevgep535, align 8
  %194 = insertelement <2 x double> poison, double %.2807.epil, i64 0
  %195 = shufflevector <2 x double> %194, <2 x double> poison, <2 x i32> zeroinitializer
  %196 = insertelement <2 x double> poison, double %.2822.epil, i64 0
  %197 = insertelement <2 x double> %196, double %.2834.epil, i64 1
  %198 = fmul <2 x double> %195, %197
  %199 = fadd <2 x double> %189, %198
  %epil.iter213.next = add i64 %epil.iter213, 1
  %epil.iter213.cmp.not = icmp eq i64 %xtraiter212, %epil.iter213.next
  br i1 %epil.iter213.cmp.not, label %B3122, label %B2988.epil, !llvm.loop !9

B3122:                                            ; preds = %B2988.epil, %B3122.loopexit.unr-lcssa, %B2826.endif
  %acc_v.2.2.lcssa = phi double [ 0.000000e+00, %B2826.endif ], [ %.2813.3, %B3122.loopexit.unr-lcssa ], [ %.2813.epil, %B2988.epil ]
  %200 = phi <2 x double> [ zeroinitializer, %B2826.endif ], [ %186, %B3122.loopexit.unr-lcssa ], [ %199, %B2988.epil ]
  %.2855.not = icmp slt i64 %.935836941, %.525
  br i1 %.2855.not, label %B4008, label %B3136

B3136:                                            ; preds = %B3122
  %.2863 = icmp eq i64 %.935836941, %.525
  br i1 %.2863, label %B3208, label %B3158

B3158:                                            ; preds = %B3136
  %.2883 = icmp eq i64 %kb.4.1948, %.2881
  br i1 %.2883, label %B3182, label %B3198

B3182:                                            ; preds = %B3158
  %.2888 = add nsw i64 %b.3.1947, 1
  br label %B3208

B3198:                                            ; preds = %B3158
  %.2903 = add nsw i64 %kb.4.1948, 1
  br label %B3208

B3208:                                            ; preds = %B3136, %B3198, %B3182
  %b.5.3 = phi i64 [ %b.3.1947, %B3198 ], [ %.2888, %B3182 ], [ %.539, %B3136 ]
  %kb.6.3 = phi i64 [ %.2903, %B3198 ], [ %.546, %B3182 ], [ %.546, %B3136 ]
  %.2910 = shl nsw i64 %kb.6.3, 1
  %.2912 = getelementptr double, ptr %arg.plain, i64 %.2910
  %.2919 = or disjoint i64 %.2910, 1
  %.2921 = getelementptr double, ptr %arg.plain, i64 %.2919
  %.2933.idx = mul i64 %b.5.3, 112
  %.2933 = getelementptr i8, ptr %arg.acc, i64 %.2933.idx
  %.2960 = getelementptr i8, ptr %.2933, i64 16
  %.2961 = load double, ptr %.2960, align 8
  %.2965 = getelementptr double, ptr %arg.trend, i64 %.2910
  %.2976 = getelementptr i8, ptr %.2933, i64 24
  %.2982 = getelementptr double, ptr %arg.trend, i64 %.2919
  %.2994 = fcmp ogt double %v.2.1945, %.196
  %"$phi3508.2.2.3" = select i1 %.2994, double %v.2.1945, double %.196
  %201 = load <2 x double>, ptr %.2912, align 8
  %.2922 = load double, ptr %.2921, align 8
  %202 = load <2 x double>, ptr %.2933, align 8
  %203 = insertelement <2 x double> poison, double %y.4.2, i64 0
  %204 = shufflevector <2 x double> %203, <2 x double> poison, <2 x i32> zeroinitializer
  %205 = insertelement <2 x double> %201, double %.2922, i64 1
  %206 = fmul <2 x double> %204, %205
  %207 = fadd <2 x double> %206, %202
  store <2 x double> %207, ptr %.2933, align 8
  %.2966 = load double, ptr %.2965, align 8
  %.2968 = fmul double %"$phi1720.2.2.2", %.2966
  %.2969 = fadd double %.2961, %.2968
  store double %.2969, ptr %.2960, align 8
  %.2983 = load double, ptr %.2982, align 8
  %208 = load <4 x double>, ptr %.2976, align 8
  %209 = insertelement <4 x double> poison, double %"$phi1720.2.2.2", i64 0
  %210 = shufflevector <2 x double> %201, <2 x double> poison, <4 x i32> <i32 poison, i32 0, i32 1, i32 0>
  %211 = insertelement <4 x double> %210, double %.2983, i64 0
  %.3060 = getelementptr i8, ptr %.2933, i64 56
  %212 = insertelement <2 x double> poison, double %"$phi3508.2.2.3", i64 0
  %213 = insertelement <2 x double> %212, double %nv.2.1946, i64 1
  %214 = fdiv <2 x double> %213, %21
  %215 = extractelement <2 x double> %214, i64 0
  %.3023 = tail call double @llvm.log.f64(double %215)
  %216 = insertelement <4 x double> %209, double %.3023, i64 1
  %217 = shufflevector <2 x double> %214, <2 x double> poison, <4 x i32> <i32 0, i32 poison, i32 poison, i32 poison>
  %218 = shufflevector <4 x double> %216, <4 x double> %217, <4 x i32> <i32 0, i32 1, i32 1, i32 4>
  %219 = fmul <4 x double> %218, %211
  %220 = fadd <4 x double> %208, %219
  store <4 x double> %220, ptr %.2976, align 8
  %221 = load <4 x double>, ptr %.3060, align 8
  %222 = shufflevector <2 x double> %214, <2 x double> %200, <4 x i32> <i32 0, i32 1, i32 1, i32 2>
  %223 = shufflevector <2 x double> %201, <2 x double> poison, <2 x i32> <i32 poison, i32 0>
  %224 = insertelement <2 x double> %223, double %.2922, i64 0
  %225 = shufflevector <2 x double> %224, <2 x double> poison, <4 x i32> <i32 0, i32 1, i32 0, i32 1>
  %226 = fmul <4 x double> %222, %225
  %227 = fadd <4 x double> %226, %221
  store <4 x double> %227, ptr %.3060, align 8
  %.3117 = getelementptr i8, ptr %.2933, i64 88
  %228 = load <2 x double>, ptr %.3117, align 8
  %229 = fmul <2 x double> %200, %224
  %230 = fadd <2 x double> %229, %228
  store <2 x double> %230, ptr %.3117, align 8
  %.3147 = getelementptr i8, ptr %.2933, i64 104
  %.3148 = load double, ptr %.3147, align 8
  %231 = extractelement <2 x double> %200, i64 1
  %.3151 = fmul double %231, %.2922
  %.3156 = fadd double %.3151, %.3148
  store double %.3156, ptr %.3147, align 8
  br label %B4008

B4008:                                            ; preds = %B3208, %B3122
  %b.4.2 = phi i64 [ %b.5.3, %B3208 ], [ %b.3.1947, %B3122 ]
  %kb.5.2 = phi i64 [ %kb.6.3, %B3208 ], [ %kb.4.1948, %B3122 ]
  %.3175 = fmul double %.118, %nv.2.1946
  %.3182 = getelementptr double, ptr %arg.noise, i64 %.2256
  %.3183 = load double, ptr %.3182, align 8
  %.3184 = fadd double %.3175, %.3183
  %.3190 = fmul double %.118, %v.2.1945
  %.3194 = fadd double %.3190, %acc_v.2.2.lcssa
  %.3205 = fadd double %.3194, %.3183
  %.3212 = fcmp ogt double %.3205, %.3210
  %"$phi4104.2.2.2" = select i1 %.3212, double %.3205, double %.3210
  %.3236 = fcmp olt double %"$phi4104.2.2.2", %.188
  %"$phi4124.2.2.2" = select i1 %.3236, double %"$phi4104.2.2.2", double %.188
  %exitcond1294.not = icmp eq i64 %.503, %.942
  br i1 %exitcond1294.not, label %B4130, label %B1002

B4130:                                            ; preds = %B4008, %B944.endif, %B2812
  %scevgep248 = getelementptr i8, ptr %lsr.iv, i64 %25
  %scevgep328 = getelementptr i8, ptr %lsr.iv327, i64 %25
  %scevgep283 = getelementptr i8, ptr %lsr.iv282, i64 %25
  %scevgep309 = getelementptr i8, ptr %lsr.iv308, i64 %25
  %scevgep319 = getelementptr i8, ptr %lsr.iv318, i64 %25
  %scevgep514 = getelementptr i8, ptr %lsr.iv513, i64 %63
  %scevgep524 = getelementptr i8, ptr %lsr.iv523, i64 %63
  %scevgep533 = getelementptr i8, ptr %lsr.iv532, i64 %63
  %scevgep537 = getelementptr i8, ptr %lsr.iv536, i64 %63
  %exitcond1295.not = icmp eq i64 %.438, %.63
  br i1 %exitcond1295.not, label %common.ret, label %B472.endif

common.ret:                                       ; preds = %B4130, %B0.else.if
  store ptr null, ptr %retptr, align 8
  ret i32 0

B4135.thread:                                     ; preds = %B2684
  %exitcond1291.not6 = icmp eq i64 %55, %.2356802804
  %232 = add i64 %.2356802804, 1
  br i1 %exitcond1291.not6, label %B2812, label %B2684.outer

B2684.outer:                                      ; preds = %B2684.outer.preheader, %B4135.thread
  %bad.2.2807.ph = phi i1 [ true, %B4135.thread ], [ false, %B2684.outer.preheader ]
  %log_peak.2.2806.ph = phi double [ %log_peak.2.2806, %B4135.thread ], [ 0xFFF0000000000000, %B2684.outer.preheader ]
  %.2356802804.ph = phi i64 [ %232, %B4135.thread ], [ 0, %B2684.outer.preheader ]
  br label %B2684

B472.endif:                                       ; preds = %B472.endif.lr.ph, %B4130
  %lsr.iv536 = phi ptr [ %arg.rows_re, %B472.endif.lr.ph ], [ %scevgep537, %B4130 ]
  %lsr.iv532 = phi ptr [ %arg.rows_im, %B472.endif.lr.ph ], [ %scevgep533, %B4130 ]
  %lsr.iv523 = phi ptr [ %scevgep522, %B472.endif.lr.ph ], [ %scevgep524, %B4130 ]
  %lsr.iv513 = phi ptr [ %scevgep512, %B472.endif.lr.ph ], [ %scevgep514, %B4130 ]
  %lsr.iv327 = phi ptr [ %arg.f0, %B472.endif.lr.ph ], [ %scevgep328, %B4130 ]
  %lsr.iv318 = phi ptr [ %invariant.gep, %B472.endif.lr.ph ], [ %scevgep319, %B4130 ]
  %lsr.iv308 = phi ptr [ %scevgep307, %B472.endif.lr.ph ], [ %scevgep309, %B4130 ]
  %lsr.iv282 = phi ptr [ %scevgep281, %B472.endif.lr.ph ], [ %scevgep283, %B4130 ]
  %lsr.iv = phi ptr [ %scevgep247, %B472.endif.lr.ph ], [ %scevgep248, %B4130 ]
  %.4319731095 = phi i64 [ 0, %B472.endif.lr.ph ], [ %.438, %B4130 ]
  %233 = icmp sgt i64 %.55, 0
  %234 = mul i64 %14, %.4319731095
  %235 = add i64 %13, %234
  %.438 = add nuw nsw i64 %.4319731095, 1
  %.469.idx = mul i64 %.4319731095, 24
  %.469 = getelementptr i8, ptr %arg.job_f, i64 %.469.idx
  %.470 = load double, ptr %.469, align 8
  %.478 = getelementptr i8, ptr %.469, i64 8
  %.479 = load double, ptr %.478, align 8
  %.487 = getelementptr i8, ptr %.469, i64 16
  %.488 = load double, ptr %.487, align 8
  %.495.idx = shl i64 %.4319731095, 6
  %.495 = getelementptr i8, ptr %arg.job_i, i64 %.495.idx
  %.496 = load i64, ptr %.495, align 8
  %.502 = getelementptr i8, ptr %.495, i64 8
  %.503 = load i64, ptr %.502, align 8
  %.509 = getelementptr i8, ptr %.495, i64 16
  %.510 = load i64, ptr %.509, align 8
  %.517 = getelementptr i8, ptr %.495, i64 24
  %.518 = load i64, ptr %.517, align 8
  %.524 = getelementptr i8, ptr %.495, i64 32
  %.525 = load i64, ptr %.524, align 8
  %.531 = getelementptr i8, ptr %.495, i64 40
  %.532 = load i64, ptr %.531, align 8
  %.538 = getelementptr i8, ptr %.495, i64 48
  %.539 = load i64, ptr %.538, align 8
  %.545 = getelementptr i8, ptr %.495, i64 56
  %.546 = load i64, ptr %.545, align 8
  br i1 %233, label %iter.check153, label %B856.endif

iter.check153:                                    ; preds = %B472.endif
  %236 = icmp ult i64 %.55, 4
  %237 = mul i64 %18, %.4319731095
  %238 = add i64 %17, %237
  %diff.check149 = icmp ult i64 %238, 128
  %or.cond182 = select i1 %236, i1 true, i1 %diff.check149
  br i1 %or.cond182, label %B812.preheader, label %vector.main.loop.iter.check155

vector.main.loop.iter.check155:                   ; preds = %iter.check153
  %239 = icmp ult i64 %.55, 16
  br i1 %239, label %vec.epilog.ph172, label %vector.body159.preheader

vector.body159.preheader:                         ; preds = %vector.main.loop.iter.check155
  br label %vector.body159

vector.body159:                                   ; preds = %vector.body159.preheader, %vector.body159
  %index160 = phi i64 [ %index.next165, %vector.body159 ], [ 0, %vector.body159.preheader ]
  %240 = shl i64 %index160, 3
  %scevgep254 = getelementptr i8, ptr %lsr.iv, i64 %240
  %scevgep255 = getelementptr i8, ptr %scevgep254, i64 -96
  %241 = shl i64 %index160, 3
  %scevgep252 = getelementptr i8, ptr %lsr.iv, i64 %241
  %scevgep253 = getelementptr i8, ptr %scevgep252, i64 -64
  %242 = shl i64 %index160, 3
  %scevgep250 = getelementptr i8, ptr %lsr.iv, i64 %242
  %scevgep251 = getelementptr i8, ptr %scevgep250, i64 -32
  %243 = shl i64 %index160, 3
  %scevgep249 = getelementptr i8, ptr %lsr.iv, i64 %243
  %wide.load161 = load <4 x double>, ptr %scevgep255, align 8
  %wide.load162 = load <4 x double>, ptr %scevgep253, align 8
  %wide.load163 = load <4 x double>, ptr %scevgep251, align 8
  %wide.load164 = load <4 x double>, ptr %scevgep249, align 8
  %sunkaddr620 = mul i64 %index160, 8
  %sunkaddr621 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr620
  store <4 x double> %wide.load161, ptr %sunkaddr621, align 8
  %sunkaddr622 = mul i64 %index160, 8
  %sunkaddr623 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr622
  %sunkaddr624 = getelementptr i8, ptr %sunkaddr623, i64 32
  store <4 x double> %wide.load162, ptr %sunkaddr624, align 8
  %sunkaddr625 = mul i64 %index160, 8
  %sunkaddr626 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr625
  %sunkaddr627 = getelementptr i8, ptr %sunkaddr626, i64 64
  store <4 x double> %wide.load163, ptr %sunkaddr627, align 8
  %sunkaddr628 = mul i64 %index160, 8
  %sunkaddr629 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr628
  %sunkaddr630 = getelementptr i8, ptr %sunkaddr629, i64 96
  store <4 x double> %wide.load164, ptr %sunkaddr630, align 8
  %index.next165 = add nuw i64 %index160, 16
  %244 = icmp eq i64 %n.vec158, %index.next165
  br i1 %244, label %middle.block166, label %vector.body159, !llvm.loop !10

middle.block166:                                  ; preds = %vector.body159
  %245 = icmp eq i64 %.55, %n.vec158
  br i1 %245, label %B856.endif, label %vec.epilog.iter.check170

vec.epilog.iter.check170:                         ; preds = %middle.block166
  %246 = and i64 %.55, 12
  %247 = icmp eq i64 %246, 0
  br i1 %247, label %B812.preheader, label %vec.epilog.ph172, !prof !11

vec.epilog.ph172:                                 ; preds = %vector.main.loop.iter.check155, %vec.epilog.iter.check170
  %vec.epilog.resume.val168 = phi i64 [ %n.vec158, %vec.epilog.iter.check170 ], [ 0, %vector.main.loop.iter.check155 ]
  br label %vec.epilog.vector.body175

vec.epilog.vector.body175:                        ; preds = %vec.epilog.vector.body175, %vec.epilog.ph172
  %index176 = phi i64 [ %vec.epilog.resume.val168, %vec.epilog.ph172 ], [ %index.next178, %vec.epilog.vector.body175 ]
  %248 = shl i64 %index176, 3
  %scevgep259 = getelementptr i8, ptr %lsr.iv327, i64 %248
  %wide.load177 = load <4 x double>, ptr %scevgep259, align 8
  %249 = shl i64 %index176, 3
  %scevgep256 = getelementptr i8, ptr %arg.scratch, i64 %249
  store <4 x double> %wide.load177, ptr %scevgep256, align 8
  %index.next178 = add nuw i64 %index176, 4
  %250 = icmp eq i64 %n.vec174, %index.next178
  br i1 %250, label %vec.epilog.middle.block179, label %vec.epilog.vector.body175, !llvm.loop !12

vec.epilog.middle.block179:                       ; preds = %vec.epilog.vector.body175
  %251 = icmp eq i64 %.55, %n.vec174
  br i1 %251, label %B856.endif, label %B812.preheader

B812.preheader:                                   ; preds = %iter.check153, %vec.epilog.iter.check170, %vec.epilog.middle.block179
  %.636731733.ph = phi i64 [ 0, %iter.check153 ], [ %n.vec158, %vec.epilog.iter.check170 ], [ %n.vec174, %vec.epilog.middle.block179 ]
  %252 = sub nsw i64 %.55, %.636731733.ph
  %xtraiter = and i64 %252, 7
  %lcmp.mod.not = icmp eq i64 %xtraiter, 0
  br i1 %lcmp.mod.not, label %B812.prol.loopexit, label %B812.prol.preheader

B812.prol.preheader:                              ; preds = %B812.preheader
  br label %B812.prol

B812.prol:                                        ; preds = %B812.prol.preheader, %B812.prol
  %lsr.iv264 = phi i64 [ %xtraiter, %B812.prol.preheader ], [ %lsr.iv.next, %B812.prol ]
  %.636731733.prol = phi i64 [ %.643.prol, %B812.prol ], [ %.636731733.ph, %B812.prol.preheader ]
  %.643.prol = add nuw i64 %.636731733.prol, 1
  %253 = shl i64 %.636731733.prol, 3
  %scevgep263 = getelementptr i8, ptr %lsr.iv327, i64 %253
  %.674.prol = load double, ptr %scevgep263, align 8
  %254 = shl i64 %.636731733.prol, 3
  %scevgep260 = getelementptr i8, ptr %arg.scratch, i64 %254
  store double %.674.prol, ptr %scevgep260, align 8
  %lsr.iv.next = add nsw i64 %lsr.iv264, -1
  %prol.iter.cmp.not = icmp eq i64 %lsr.iv.next, 0
  br i1 %prol.iter.cmp.not, label %B812.prol.loopexit, label %B812.prol, !llvm.loop !13

B812.prol.loopexit:                               ; preds = %B812.prol, %B812.preheader
  %.636731733.unr = phi i64 [ %.636731733.ph, %B812.preheader ], [ %.643.prol, %B812.prol ]
  %255 = sub nsw i64 %.636731733.ph, %.55
  %256 = icmp ugt i64 %255, -8
  br i1 %256, label %B856.endif, label %B812.preheader239

B812.preheader239:                                ; preds = %B812.prol.loopexit
  br label %B812

B856.endif:                                       ; preds = %B812, %B812.prol.loopexit, %middle.block166, %vec.epilog.middle.block179, %B472.endif
  %257 = icmp sgt i64 %.57, -2
  br i1 %257, label %iter.check115, label %B944.endif

iter.check115:                                    ; preds = %B856.endif
  %258 = icmp ult i64 %16, 4
  %diff.check111 = icmp ult i64 %235, 128
  %or.cond183 = select i1 %258, i1 true, i1 %diff.check111
  br i1 %or.cond183, label %B894.preheader, label %vector.main.loop.iter.check117

vector.main.loop.iter.check117:                   ; preds = %iter.check115
  %259 = icmp ult i64 %16, 16
  br i1 %259, label %vec.epilog.ph134, label %vector.body121.preheader

vector.body121.preheader:                         ; preds = %vector.main.loop.iter.check117
  br label %vector.body121

vector.body121:                                   ; preds = %vector.body121.preheader, %vector.body121
  %index122 = phi i64 [ %index.next127, %vector.body121 ], [ 0, %vector.body121.preheader ]
  %260 = shl i64 %index122, 3
  %scevgep315 = getelementptr i8, ptr %lsr.iv308, i64 %260
  %scevgep316 = getelementptr i8, ptr %scevgep315, i64 -96
  %261 = shl i64 %index122, 3
  %scevgep313 = getelementptr i8, ptr %lsr.iv308, i64 %261
  %scevgep314 = getelementptr i8, ptr %scevgep313, i64 -64
  %262 = shl i64 %index122, 3
  %scevgep311 = getelementptr i8, ptr %lsr.iv308, i64 %262
  %scevgep312 = getelementptr i8, ptr %scevgep311, i64 -32
  %263 = shl i64 %index122, 3
  %scevgep310 = getelementptr i8, ptr %lsr.iv308, i64 %263
  %wide.load123 = load <4 x double>, ptr %scevgep316, align 8
  %wide.load124 = load <4 x double>, ptr %scevgep314, align 8
  %wide.load125 = load <4 x double>, ptr %scevgep312, align 8
  %wide.load126 = load <4 x double>, ptr %scevgep310, align 8
  %264 = shl i64 %index122, 3
  %scevgep305 = getelementptr i8, ptr %scevgep299, i64 %264
  %scevgep306 = getelementptr i8, ptr %scevgep305, i64 -96
  %265 = shl i64 %index122, 3
  %scevgep303 = getelementptr i8, ptr %scevgep299, i64 %265
  %scevgep304 = getelementptr i8, ptr %scevgep303, i64 -64
  %266 = shl i64 %index122, 3
  %scevgep301 = getelementptr i8, ptr %scevgep299, i64 %266
  %scevgep302 = getelementptr i8, ptr %scevgep301, i64 -32
  %267 = shl i64 %index122, 3
  %scevgep300 = getelementptr i8, ptr %scevgep299, i64 %267
  store <4 x double> %wide.load123, ptr %scevgep306, align 8
  store <4 x double> %wide.load124, ptr %scevgep304, align 8
  store <4 x double> %wide.load125, ptr %scevgep302, align 8
  store <4 x double> %wide.load126, ptr %scevgep300, align 8
  %index.next127 = add nuw i64 %index122, 16
  %268 = icmp eq i64 %n.vec120, %index.next127
  br i1 %268, label %middle.block128, label %vector.body121, !llvm.loop !14

middle.block128:                                  ; preds = %vector.body121
  %269 = icmp eq i64 %16, %n.vec120
  br i1 %269, label %B944.endif, label %vec.epilog.iter.check132

vec.epilog.iter.check132:                         ; preds = %middle.block128
  %270 = and i64 %16, 12
  %271 = icmp eq i64 %270, 0
  br i1 %271, label %B894.preheader, label %vec.epilog.ph134, !prof !11

vec.epilog.ph134:                                 ; preds = %vector.main.loop.iter.check117, %vec.epilog.iter.check132
  %vec.epilog.resume.val130 = phi i64 [ %n.vec120, %vec.epilog.iter.check132 ], [ 0, %vector.main.loop.iter.check117 ]
  br label %vec.epilog.vector.body137

vec.epilog.vector.body137:                        ; preds = %vec.epilog.vector.body137, %vec.epilog.ph134
  %index138 = phi i64 [ %vec.epilog.resume.val130, %vec.epilog.ph134 ], [ %index.next140, %vec.epilog.vector.body137 ]
  %272 = shl i64 %index138, 3
  %scevgep320 = getelementptr i8, ptr %lsr.iv318, i64 %272
  %wide.load139 = load <4 x double>, ptr %scevgep320, align 8
  %273 = shl i64 %index138, 3
  %scevgep317 = getelementptr i8, ptr %1, i64 %273
  store <4 x double> %wide.load139, ptr %scevgep317, align 8
  %index.next140 = add nuw i64 %index138, 4
  %274 = icmp eq i64 %n.vec136, %index.next140
  br i1 %274, label %vec.epilog.middle.block141, label %vec.epilog.vector.body137, !llvm.loop !15

vec.epilog.middle.block141:                       ; preds = %vec.epilog.vector.body137
  %275 = icmp eq i64 %16, %n.vec136
  br i1 %275, label %B944.endif, label %B894.preheader

B894.preheader:                                   ; preds = %iter.check115, %vec.epilog.iter.check132, %vec.epilog.middle.block141
  %.765736740.ph = phi i64 [ %storemerge707, %iter.check115 ], [ %ind.end145, %vec.epilog.iter.check132 ], [ %19, %vec.epilog.middle.block141 ]
  %.772737739.ph = phi i64 [ 0, %iter.check115 ], [ %n.vec120, %vec.epilog.iter.check132 ], [ %n.vec136, %vec.epilog.middle.block141 ]
  %276 = add i64 %.765736740.ph, 1
  %277 = shl i64 %.772737739.ph, 3
  %278 = add i64 %26, %277
  br label %B894

B944.endif:                                       ; preds = %B894, %middle.block128, %vec.epilog.middle.block141, %B856.endif
  %.929924.not = icmp slt i64 %.503, 1
  br i1 %.929924.not, label %B4130, label %B1002.lr.ph

B1002.lr.ph:                                      ; preds = %B944.endif
  %.1183 = uitofp nneg i64 %.518 to double
  %.2880 = add i64 %.532, -1
  %.2881 = add i64 %.2880, %.546
  br label %B1002

B1016.endif.endif:                                ; preds = %B1002
  %.995 = add nuw nsw i64 %sig_end.2.1950, 64
  %.13.i = tail call i64 @llvm.smin.i64(i64 %.995, i64 %.503)
  %.1066 = sub i64 %.13.i, %sig_end.2.1950
  %.1115745.not = icmp slt i64 %.1066, 1
  br i1 %.1115745.not, label %B1294, label %B1102.lr.ph

B1102.lr.ph:                                      ; preds = %B1016.endif.endif
  %.neg = add i64 %sig_end.2.1950, 1
  %xtraiter196 = and i64 %.1066, 1
  %lcmp.mod197.not = icmp eq i64 %xtraiter196, 0
  br i1 %lcmp.mod197.not, label %B1102.prol.loopexit, label %B1102.prol

B1102.prol:                                       ; preds = %B1102.lr.ph
  %279 = icmp sgt i64 %.518, 1
  %.1124.prol = add nsw i64 %.1066, -1
  %.1128.prol = add nuw i64 %sig_end.2.1950, 1
  %.1177.prol = icmp slt i64 %sig_end.2.1950, %.518
  %or.cond.prol = and i1 %279, %.1177.prol
  %.1180.prol = sitofp i64 %sig_end.2.1950 to double
  br i1 %or.cond.prol, label %B1132.prol, label %B1216.prol

B1132.prol:                                       ; preds = %B1102.prol
  %.1181.prol = fmul double %.1180.prol, 0x400921FB54442D18
  %.1187.prol = fdiv double %.1181.prol, %.1183
  %.1188.prol = tail call double @llvm.cos.f64(double %.1187.prol)
  %.1189.prol = fsub double 1.000000e+00, %.1188.prol
  %.1190.prol = fmul double %.1189.prol, 5.000000e-01
  br label %B1216.prol

B1216.prol:                                       ; preds = %B1132.prol, %B1102.prol
  %env.2.4.prol = phi double [ %.1190.prol, %B1132.prol ], [ 1.000000e+00, %B1102.prol ]
  %.1198.prol = fmul double %.479, %env.2.4.prol
  %.1204.prol = fmul double %.488, %.1180.prol
  %.1205.prol = tail call double @llvm.sin.f64(double %.1204.prol)
  %.1206.prol = fmul double %.1205.prol, %.1198.prol
  %sunkaddr631 = mul i64 %.339, 8
  %sunkaddr632 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr631
  store double %.1206.prol, ptr %sunkaddr632, align 8
  br label %B1102.prol.loopexit

B1102.prol.loopexit:                              ; preds = %B1216.prol, %B1102.lr.ph
  %.1114743747.unr = phi i64 [ %.1066, %B1102.lr.ph ], [ %.1124.prol, %B1216.prol ]
  %.1121744746.unr = phi i64 [ %sig_end.2.1950, %B1102.lr.ph ], [ %.1128.prol, %B1216.prol ]
  %280 = icmp eq i64 %.503, %.neg
  br i1 %280, label %B1294, label %B1102.preheader

B1102.preheader:                                  ; preds = %B1102.prol.loopexit
  %281 = add i64 %.1114743747.unr, 2
  %282 = shl i64 %.1121744746.unr, 3
  %283 = shl i64 %sig_end.2.1950, 3
  %284 = sub i64 %282, %283
  %scevgep333 = getelementptr i8, ptr %scevgep332, i64 %284
  br label %B1102

B1438.endif:                                      ; preds = %B1294
  %.1273.le = tail call double @llvm.rint.f64(double %.1390)
  %.1282 = fcmp ogt double %.1273.le, 1.000000e+00
  %"$phi1418.2.2.2" = select i1 %.1282, double %.1273.le, double 1.000000e+00
  %.1304 = fcmp olt double %"$phi1418.2.2.2", %.124
  %"$phi1438.2.2.2" = select i1 %.1304, double %"$phi1418.2.2.2", double %.124
  %.5.i = fptosi double %"$phi1438.2.2.2" to i64
  %.1355 = getelementptr double, ptr %arg.log_table, i64 %.5.i
  %.1356 = load double, ptr %.1355, align 8
  %.1360 = fcmp oeq double %.1356, 0.000000e+00
  br i1 %.1360, label %B1498, label %B1628

B1784.endif:                                      ; preds = %B1760, %B1628
  %"$phi1784.2.2.2" = phi double [ %.1518, %B1760 ], [ %"$phi1720.2.2.2", %B1628 ]
  %285 = icmp slt i64 %.312, 1
  %sunkaddr633 = mul i64 %.263, 8
  %sunkaddr634 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr633
  %sunkaddr635 = getelementptr i8, ptr %sunkaddr634, i64 8
  %.1536 = load double, ptr %sunkaddr635, align 8
  %sunkaddr636 = mul i64 %.55, 8
  %sunkaddr637 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr636
  store double %"$phi1784.2.2.2", ptr %sunkaddr637, align 8
  %sunkaddr638 = mul i64 %.55, 8
  %sunkaddr639 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr638
  %sunkaddr640 = getelementptr i8, ptr %sunkaddr639, i64 8
  store double %.1536, ptr %sunkaddr640, align 8
  br i1 %285, label %B2444.endif, label %B1890.endif.preheader

B1890.endif.preheader:                            ; preds = %B1784.endif
  br label %B1890.endif

B1890.endif:                                      ; preds = %B1890.endif.preheader, %B2270
  %lsr.iv345 = phi ptr [ %arg.mech, %B1890.endif.preheader ], [ %scevgep346, %B2270 ]
  %.1630774782 = phi i64 [ %.1640, %B2270 ], [ %storemerge711, %B1890.endif.preheader ]
  %.1637775781 = phi i64 [ %.1644, %B2270 ], [ 0, %B1890.endif.preheader ]
  %286 = icmp sgt i64 %..320, 0
  %.1640 = add nsw i64 %.1630774782, -1
  %.1644 = add nuw nsw i64 %.1637775781, 8
  br i1 %286, label %B1962.preheader, label %B2270

B1962.preheader:                                  ; preds = %B1890.endif
  %287 = icmp ult i64 %..320, 4
  br i1 %287, label %B1962.epil.preheader, label %B1962.preheader234

B1962.preheader234:                               ; preds = %B1962.preheader
  br label %B1962

B2444.endif:                                      ; preds = %B2270, %B1784.endif
  %288 = icmp ult i64 %2, %const_mat546
  br i1 %288, label %iter.check68, label %B2530.endif

iter.check68:                                     ; preds = %B2444.endif
  %289 = icmp ult i64 %storemerge712, 4
  br i1 %289, label %B2486.preheader, label %vector.main.loop.iter.check70

vector.main.loop.iter.check70:                    ; preds = %iter.check68
  %290 = icmp ult i64 %storemerge712, 16
  br i1 %290, label %vec.epilog.ph94, label %vector.body74.preheader

vector.body74.preheader:                          ; preds = %vector.main.loop.iter.check70
  br label %vector.body74

vector.body74:                                    ; preds = %vector.body74.preheader, %vector.body74
  %lsr.iv366 = phi i64 [ 0, %vector.body74.preheader ], [ %lsr.iv.next367, %vector.body74 ]
  %291 = shl i64 %lsr.iv366, 3
  %scevgep382 = getelementptr i8, ptr %scevgep368, i64 %291
  %scevgep383 = getelementptr i8, ptr %scevgep382, i64 -8
  %292 = shl i64 %lsr.iv366, 3
  %scevgep380 = getelementptr i8, ptr %scevgep368, i64 %292
  %scevgep381 = getelementptr i8, ptr %scevgep380, i64 -40
  %293 = shl i64 %lsr.iv366, 3
  %scevgep378 = getelementptr i8, ptr %scevgep368, i64 %293
  %scevgep379 = getelementptr i8, ptr %scevgep378, i64 -72
  %294 = shl i64 %lsr.iv366, 3
  %scevgep376 = getelementptr i8, ptr %scevgep368, i64 %294
  %scevgep377 = getelementptr i8, ptr %scevgep376, i64 -104
  %wide.load76 = load <4 x double>, ptr %scevgep383, align 8
  %wide.load77 = load <4 x double>, ptr %scevgep381, align 8
  %wide.load78 = load <4 x double>, ptr %scevgep379, align 8
  %wide.load79 = load <4 x double>, ptr %scevgep377, align 8
  %295 = shl i64 %lsr.iv366, 3
  %scevgep375 = getelementptr i8, ptr %scevgep368, i64 %295
  %296 = shl i64 %lsr.iv366, 3
  %scevgep373 = getelementptr i8, ptr %scevgep368, i64 %296
  %scevgep374 = getelementptr i8, ptr %scevgep373, i64 -32
  %297 = shl i64 %lsr.iv366, 3
  %scevgep371 = getelementptr i8, ptr %scevgep368, i64 %297
  %scevgep372 = getelementptr i8, ptr %scevgep371, i64 -64
  %298 = shl i64 %lsr.iv366, 3
  %scevgep369 = getelementptr i8, ptr %scevgep368, i64 %298
  %scevgep370 = getelementptr i8, ptr %scevgep369, i64 -96
  store <4 x double> %wide.load76, ptr %scevgep375, align 8
  store <4 x double> %wide.load77, ptr %scevgep374, align 8
  store <4 x double> %wide.load78, ptr %scevgep372, align 8
  store <4 x double> %wide.load79, ptr %scevgep370, align 8
  %lsr.iv.next367 = add i64 %lsr.iv366, -16
  %299 = icmp eq i64 %43, %lsr.iv.next367
  br i1 %299, label %middle.block88, label %vector.body74, !llvm.loop !16

middle.block88:                                   ; preds = %vector.body74
  %300 = icmp eq i64 %storemerge712, %n.vec73
  br i1 %300, label %B2530.endif, label %vec.epilog.iter.check92

vec.epilog.iter.check92:                          ; preds = %middle.block88
  %301 = and i64 %storemerge712, 12
  %302 = icmp eq i64 %301, 0
  br i1 %302, label %B2486.preheader, label %vec.epilog.ph94, !prof !11

vec.epilog.ph94:                                  ; preds = %vector.main.loop.iter.check70, %vec.epilog.iter.check92
  %vec.epilog.resume.val90 = phi i64 [ %n.vec73, %vec.epilog.iter.check92 ], [ 0, %vector.main.loop.iter.check70 ]
  %303 = mul i64 %vec.epilog.resume.val90, -1
  br label %vec.epilog.vector.body97

vec.epilog.vector.body97:                         ; preds = %vec.epilog.vector.body97, %vec.epilog.ph94
  %lsr.iv384 = phi i64 [ %lsr.iv.next385, %vec.epilog.vector.body97 ], [ %303, %vec.epilog.ph94 ]
  %304 = shl i64 %lsr.iv384, 3
  %scevgep388 = getelementptr i8, ptr %scevgep386, i64 %304
  %scevgep389 = getelementptr i8, ptr %scevgep388, i64 -8
  %wide.load99 = load <4 x double>, ptr %scevgep389, align 8
  %305 = shl i64 %lsr.iv384, 3
  %scevgep387 = getelementptr i8, ptr %scevgep386, i64 %305
  store <4 x double> %wide.load99, ptr %scevgep387, align 8
  %lsr.iv.next385 = add i64 %lsr.iv384, -4
  %306 = icmp eq i64 %47, %lsr.iv.next385
  br i1 %306, label %vec.epilog.middle.block103, label %vec.epilog.vector.body97, !llvm.loop !17

vec.epilog.middle.block103:                       ; preds = %vec.epilog.vector.body97
  %307 = icmp eq i64 %storemerge712, %n.vec96
  br i1 %307, label %B2530.endif, label %B2486.preheader

B2486.preheader:                                  ; preds = %iter.check68, %vec.epilog.iter.check92, %vec.epilog.middle.block103
  %.2066787791.ph = phi i64 [ %storemerge712, %iter.check68 ], [ %ind.end, %vec.epilog.iter.check92 ], [ %22, %vec.epilog.middle.block103 ]
  %.2073788790.ph = phi i64 [ %.1987, %iter.check68 ], [ %ind.end107, %vec.epilog.iter.check92 ], [ %23, %vec.epilog.middle.block103 ]
  %308 = add nuw nsw i64 %.2066787791.ph, 1
  %309 = shl i64 %.2073788790.ph, 3
  %scevgep393 = getelementptr i8, ptr %scevgep392, i64 %309
  br label %B2486

B2530.endif:                                      ; preds = %B2486, %middle.block88, %vec.epilog.middle.block103, %B2444.endif
  %310 = icmp slt i64 %.55, 1
  br i1 %310, label %B2600.endif, label %iter.check

iter.check:                                       ; preds = %B2530.endif
  br i1 %or.cond184, label %B2562.preheader, label %vector.main.loop.iter.check

vector.main.loop.iter.check:                      ; preds = %iter.check
  %311 = icmp ult i64 %.55, 16
  br i1 %311, label %vec.epilog.ph, label %vector.body49.preheader

vector.body49.preheader:                          ; preds = %vector.main.loop.iter.check
  br label %vector.body49

vector.body49:                                    ; preds = %vector.body49.preheader, %vector.body49
  %index50 = phi i64 [ %index.next55, %vector.body49 ], [ 0, %vector.body49.preheader ]
  %312 = shl i64 %index50, 3
  %scevgep411 = getelementptr i8, ptr %scevgep405, i64 %312
  %scevgep412 = getelementptr i8, ptr %scevgep411, i64 -96
  %313 = shl i64 %index50, 3
  %scevgep409 = getelementptr i8, ptr %scevgep405, i64 %313
  %scevgep410 = getelementptr i8, ptr %scevgep409, i64 -64
  %314 = shl i64 %index50, 3
  %scevgep407 = getelementptr i8, ptr %scevgep405, i64 %314
  %scevgep408 = getelementptr i8, ptr %scevgep407, i64 -32
  %315 = shl i64 %index50, 3
  %scevgep406 = getelementptr i8, ptr %scevgep405, i64 %315
  %wide.load51 = load <4 x double>, ptr %scevgep412, align 8
  %wide.load52 = load <4 x double>, ptr %scevgep410, align 8
  %wide.load53 = load <4 x double>, ptr %scevgep408, align 8
  %wide.load54 = load <4 x double>, ptr %scevgep406, align 8
  %sunkaddr641 = mul i64 %index50, 8
  %sunkaddr642 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr641
  store <4 x double> %wide.load51, ptr %sunkaddr642, align 8
  %sunkaddr643 = mul i64 %index50, 8
  %sunkaddr644 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr643
  %sunkaddr645 = getelementptr i8, ptr %sunkaddr644, i64 32
  store <4 x double> %wide.load52, ptr %sunkaddr645, align 8
  %sunkaddr646 = mul i64 %index50, 8
  %sunkaddr647 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr646
  %sunkaddr648 = getelementptr i8, ptr %sunkaddr647, i64 64
  store <4 x double> %wide.load53, ptr %sunkaddr648, align 8
  %sunkaddr649 = mul i64 %index50, 8
  %sunkaddr650 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr649
  %sunkaddr651 = getelementptr i8, ptr %sunkaddr650, i64 96
  store <4 x double> %wide.load54, ptr %sunkaddr651, align 8
  %index.next55 = add nuw i64 %index50, 16
  %316 = icmp eq i64 %n.vec158, %index.next55
  br i1 %316, label %middle.block56, label %vector.body49, !llvm.loop !18

middle.block56:                                   ; preds = %vector.body49
  %317 = icmp eq i64 %.55, %n.vec48
  br i1 %317, label %B2600.endif, label %vec.epilog.iter.check

vec.epilog.iter.check:                            ; preds = %middle.block56
  %318 = and i64 %.55, 12
  %319 = icmp eq i64 %318, 0
  br i1 %319, label %B2562.preheader, label %vec.epilog.ph, !prof !11

vec.epilog.ph:                                    ; preds = %vector.main.loop.iter.check, %vec.epilog.iter.check
  %vec.epilog.resume.val = phi i64 [ %n.vec48, %vec.epilog.iter.check ], [ 0, %vector.main.loop.iter.check ]
  %320 = add i64 %53, %vec.epilog.resume.val
  %321 = shl i64 %vec.epilog.resume.val, 3
  %scevgep415 = getelementptr i8, ptr %arg.scratch, i64 %321
  br label %vec.epilog.vector.body

vec.epilog.vector.body:                           ; preds = %vec.epilog.vector.body, %vec.epilog.ph
  %lsr.iv416 = phi ptr [ %scevgep417, %vec.epilog.vector.body ], [ %scevgep415, %vec.epilog.ph ]
  %lsr.iv413 = phi i64 [ %lsr.iv.next414, %vec.epilog.vector.body ], [ %320, %vec.epilog.ph ]
  %sunkaddr652 = getelementptr i8, ptr %lsr.iv416, i64 %30
  %sunkaddr653 = getelementptr i8, ptr %sunkaddr652, i64 32
  %wide.load61 = load <4 x double>, ptr %sunkaddr653, align 8
  store <4 x double> %wide.load61, ptr %lsr.iv416, align 8
  %lsr.iv.next414 = add i64 %lsr.iv413, 4
  %scevgep417 = getelementptr i8, ptr %lsr.iv416, i64 32
  %322 = icmp eq i64 %lsr.iv.next414, 0
  br i1 %322, label %vec.epilog.middle.block, label %vec.epilog.vector.body, !llvm.loop !19

vec.epilog.middle.block:                          ; preds = %vec.epilog.vector.body
  %323 = icmp eq i64 %.55, %n.vec59
  br i1 %323, label %B2600.endif, label %B2562.preheader

B2562.preheader:                                  ; preds = %iter.check, %vec.epilog.iter.check, %vec.epilog.middle.block
  %.2207795797.ph = phi i64 [ 0, %iter.check ], [ %n.vec48, %vec.epilog.iter.check ], [ %n.vec59, %vec.epilog.middle.block ]
  %324 = sub nsw i64 %.55, %.2207795797.ph
  %xtraiter206 = and i64 %324, 7
  %lcmp.mod207.not = icmp eq i64 %xtraiter206, 0
  br i1 %lcmp.mod207.not, label %B2562.prol.loopexit, label %B2562.prol.preheader

B2562.prol.preheader:                             ; preds = %B2562.preheader
  %325 = shl i64 %.2207795797.ph, 3
  %scevgep419 = getelementptr i8, ptr %arg.scratch, i64 %325
  %326 = mul nsw i64 %xtraiter206, -1
  br label %B2562.prol

B2562.prol:                                       ; preds = %B2562.prol.preheader, %B2562.prol
  %lsr.iv423 = phi i64 [ 0, %B2562.prol.preheader ], [ %lsr.iv.next424, %B2562.prol ]
  %lsr.iv420 = phi ptr [ %scevgep419, %B2562.prol.preheader ], [ %scevgep421, %B2562.prol ]
  %sunkaddr654 = getelementptr i8, ptr %lsr.iv420, i64 %30
  %sunkaddr655 = getelementptr i8, ptr %sunkaddr654, i64 32
  %.2243.prol = load double, ptr %sunkaddr655, align 8
  store double %.2243.prol, ptr %lsr.iv420, align 8
  %scevgep421 = getelementptr i8, ptr %lsr.iv420, i64 8
  %lsr.iv.next424 = add nsw i64 %lsr.iv423, -1
  %prol.iter208.cmp.not = icmp eq i64 %326, %lsr.iv.next424
  br i1 %prol.iter208.cmp.not, label %B2562.prol.loopexit.loopexit, label %B2562.prol, !llvm.loop !20

B2562.prol.loopexit.loopexit:                     ; preds = %B2562.prol
  %327 = sub i64 %.2207795797.ph, %lsr.iv.next424
  br label %B2562.prol.loopexit

B2562.prol.loopexit:                              ; preds = %B2562.prol.loopexit.loopexit, %B2562.preheader
  %.2207795797.unr = phi i64 [ %.2207795797.ph, %B2562.preheader ], [ %327, %B2562.prol.loopexit.loopexit ]
  %328 = sub nsw i64 %.2207795797.ph, %.55
  %329 = icmp ugt i64 %328, -8
  br i1 %329, label %B2600.endif, label %B2562.preheader237

B2562.preheader237:                               ; preds = %B2562.prol.loopexit
  br label %B2562

B2600.endif:                                      ; preds = %B2562, %B2562.prol.loopexit, %middle.block56, %vec.epilog.middle.block, %B2530.endif
  %330 = icmp slt i64 %.59, 1
  %.2256 = add nsw i64 %.935836941, %.496
  %.2258 = getelementptr double, ptr %arg.dist, i64 %.2256
  %.2259 = load double, ptr %.2258, align 8
  br i1 %330, label %B2760, label %B2684.outer.preheader

B2684.outer.preheader:                            ; preds = %B2600.endif
  br label %B2684.outer

B2826.endif:                                      ; preds = %B2760
  %331 = icmp sgt i64 %.61, 0
  br i1 %331, label %B2858.preheader, label %B3122

B2858.preheader:                                  ; preds = %B2826.endif
  br i1 %or.cond185, label %B2858.preheader186, label %vector.ph

vector.ph:                                        ; preds = %B2858.preheader
  %broadcast.splatinsert = insertelement <4 x double> poison, double %.2259, i64 0
  %broadcast.splat = shufflevector <4 x double> %broadcast.splatinsert, <4 x double> poison, <4 x i32> zeroinitializer
  br label %vector.body

vector.body:                                      ; preds = %vector.body, %vector.ph
  %index = phi i64 [ 0, %vector.ph ], [ %index.next, %vector.body ]
  %332 = shl i64 %index, 3
  %scevgep459 = getelementptr i8, ptr %4, i64 %332
  %wide.load = load <4 x double>, ptr %scevgep459, align 8
  %333 = fadd <4 x double> %broadcast.splat, %wide.load
  %334 = tail call <4 x double> @llvm.exp.v4f64(<4 x double> %333)
  %335 = shl i64 %index, 3
  %scevgep458 = getelementptr i8, ptr %5, i64 %335
  store <4 x double> %334, ptr %scevgep458, align 8
  %index.next = add nuw i64 %index, 4
  %336 = icmp eq i64 %n.vec, %index.next
  br i1 %336, label %middle.block, label %vector.body, !llvm.loop !21

middle.block:                                     ; preds = %vector.body
  %337 = icmp eq i64 %.61, %n.vec
  br i1 %337, label %B2988.preheader, label %B2858.preheader186

B2858.preheader186:                               ; preds = %B2858.preheader, %middle.block
  %.2622813815.ph = phi i64 [ 0, %B2858.preheader ], [ %n.vec, %middle.block ]
  %338 = sub nsw i64 %.61, %.2622813815.ph
  %xtraiter209 = and i64 %338, 7
  %lcmp.mod210.not = icmp eq i64 %xtraiter209, 0
  br i1 %lcmp.mod210.not, label %B2858.prol.loopexit, label %B2858.prol.preheader

B2858.prol.preheader:                             ; preds = %B2858.preheader186
  br label %B2858.prol

B2858.prol:                                       ; preds = %B2858.prol.preheader, %B2858.prol
  %lsr.iv462 = phi i64 [ %xtraiter209, %B2858.prol.preheader ], [ %lsr.iv.next463, %B2858.prol ]
  %.2622813815.prol = phi i64 [ %.2629.prol, %B2858.prol ], [ %.2622813815.ph, %B2858.prol.preheader ]
  %.2629.prol = add nuw i64 %.2622813815.prol, 1
  %339 = shl i64 %.2622813815.prol, 3
  %scevgep461 = getelementptr i8, ptr %4, i64 %339
  %.2660.prol = load double, ptr %scevgep461, align 8
  %.2662.prol = fadd double %.2259, %.2660.prol
  %.2663.prol = tail call double @llvm.exp.f64(double %.2662.prol)
  %340 = shl i64 %.2622813815.prol, 3
  %scevgep460 = getelementptr i8, ptr %5, i64 %340
  store double %.2663.prol, ptr %scevgep460, align 8
  %lsr.iv.next463 = add nsw i64 %lsr.iv462, -1
  %prol.iter211.cmp.not = icmp eq i64 %lsr.iv.next463, 0
  br i1 %prol.iter211.cmp.not, label %B2858.prol.loopexit, label %B2858.prol, !llvm.loop !22

B2858.prol.loopexit:                              ; preds = %B2858.prol, %B2858.preheader186
  %.2622813815.unr = phi i64 [ %.2622813815.ph, %B2858.preheader186 ], [ %.2629.prol, %B2858.prol ]
  %341 = sub nsw i64 %.2622813815.ph, %.61
  %342 = icmp ugt i64 %341, -8
  br i1 %342, label %B2988.preheader, label %B2858.preheader236

B2858.preheader236:                               ; preds = %B2858.prol.loopexit
  br label %B2858
}

; Function Attrs: mustprogress nocallback nocreateundeforpoison nofree nosync nounwind speculatable willreturn memory(none)
declare i64 @llvm.smax.i64(i64, i64) #1

; Function Attrs: mustprogress nocallback nocreateundeforpoison nofree nosync nounwind speculatable willreturn memory(none)
declare double @llvm.cos.f64(double) #1

; Function Attrs: mustprogress nocallback nocreateundeforpoison nofree nosync nounwind speculatable willreturn memory(none)
declare double @llvm.sin.f64(double) #1

; Function Attrs: mustprogress nocallback nocreateundeforpoison nofree nosync nounwind speculatable willreturn memory(none)
declare double @llvm.rint.f64(double) #1

; Function Attrs: mustprogress nocallback nocreateundeforpoison nofree nosync nounwind speculatable willreturn memory(none)
declare double @llvm.log.f64(double) #1

; Function Attrs: mustprogress nocallback nocreateundeforpoison nofree nosync nounwind speculatable willreturn memory(none)
declare double @llvm.exp.f64(double) #1

define ptr @cfunc._ZN5stmid3sim6engine10_step_runsB2v1B56c8tJTIeFIjxB2IKSgI4CrvQCk0Z4yRYcWsBAg6cJqBrMeIZJFEGM0QQAE10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a(ptr readonly captures(none) %.1, ptr readonly captures(none) %.2, ptr readonly captures(none) %.3, ptr readonly captures(none) %.4, ptr readonly captures(none) %.5, ptr readonly captures(none) %.6, ptr readonly captures(none) %.7, ptr readonly captures(none) %.8, ptr readonly captures(none) %.9, ptr readonly captures(none) %.10, ptr readonly captures(none) %.11, ptr readonly captures(none) %.12, ptr readonly captures(none) %.13, ptr captures(none) %.14, ptr captures(none) %.15, ptr captures(none) %.16, ptr writeonly captures(none) %.17, ptr writeonly captures(none) %.18) local_unnamed_addr {
entry:
  %.20 = alloca ptr, align 8
  store ptr null, ptr %.20, align 8
  %.24 = call i32 @_ZN5stmid3sim6engine10_step_runsB2v1B56c8tJTIeFIjxB2IKSgI4CrvQCk0Z4yRYcWsBAg6cJqBrMeIZJFEGM0QQAE10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a(ptr nonnull %.20, ptr nonnull poison, ptr %.1, ptr %.2, ptr %.3, ptr %.4, ptr %.5, ptr %.6, ptr %.7, ptr %.8, ptr %.9, ptr %.10, ptr %.11, ptr %.12, ptr %.13, ptr %.14, ptr %.15, ptr %.16, ptr %.17, ptr %.18) #4
  %.34 = load ptr, ptr %.20, align 8
  %.36 = alloca i32, align 4
  store i32 0, ptr %.36, align 4
  %cond = icmp eq i32 %.24, 0
  br i1 %cond, label %common.ret, label %entry.if, !prof !23

entry.if:                                         ; preds = %entry
  %.32 = icmp sgt i32 %.24, 0
  call void @numba_gil_ensure(ptr nonnull %.36)
  br i1 %.32, label %entry.if.if, label %entry.if.endif

common.ret:                                       ; preds = %entry, %.39
  ret ptr %.34

.39:                                              ; preds = %entry.if.endif, %entry.if.endif.endif.endif, %entry.if.endif.if
  %.87 = call ptr @PyUnicode_FromString(ptr nonnull @".const.<numba.core.cpu.CPUContext>")
  call void @PyErr_WriteUnraisable(ptr %.87)
  call void @Py_DecRef(ptr %.87)
  call void @numba_gil_release(ptr nonnull %.36)
  br label %common.ret

entry.if.if:                                      ; preds = %entry.if
  call void @PyErr_Clear()
  unreachable

entry.if.endif:                                   ; preds = %entry.if
  switch i32 %.24, label %entry.if.endif.endif.endif [
    i32 -3, label %entry.if.endif.if
    i32 -1, label %.39
  ]

entry.if.endif.if:                                ; preds = %entry.if.endif
  call void @PyErr_SetNone(ptr nonnull @PyExc_StopIteration)
  br label %.39

entry.if.endif.endif.endif:                       ; preds = %entry.if.endif
  call void @PyErr_SetString(ptr nonnull @PyExc_SystemError, ptr nonnull @".const.unknown error when calling native function")
  br label %.39
}

declare void @numba_gil_ensure(ptr) local_unnamed_addr

declare ptr @PyUnicode_FromString(ptr) local_unnamed_addr

declare void @PyErr_WriteUnraisable(ptr) local_unnamed_addr

declare void @Py_DecRef(ptr) local_unnamed_addr

declare void @numba_gil_release(ptr) local_unnamed_addr

declare void @PyErr_Clear() local_unnamed_addr

declare void @PyErr_SetString(ptr, ptr) local_unnamed_addr

declare void @PyErr_SetNone(ptr) local_unnamed_addr

; Function Attrs: mustprogress nocallback nocreateundeforpoison nofree nosync nounwind speculatable willreturn memory(none)
declare i64 @llvm.smin.i64(i64, i64) #1

; Function Attrs: nocallback nocreateundeforpoison nofree nosync nounwind speculatable willreturn memory(none)
declare <4 x double> @llvm.exp.v4f64(<4 x double>) #2

; Function Attrs: nocallback nofree nosync nounwind willreturn memory(inaccessiblemem: write)
declare void @llvm.assume(i1 noundef) #3

attributes #0 = { nofree norecurse nosync nounwind memory(argmem: readwrite) }
attributes #1 = { mustprogress nocallback nocreateundeforpoison nofree nosync nounwind speculatable willreturn memory(none) }
attributes #2 = { nocallback nocreateundeforpoison nofree nosync nounwind speculatable willreturn memory(none) }
attributes #3 = { nocallback nofree nosync nounwind willreturn memory(inaccessiblemem: write) }
attributes #4 = { noinline }

!0 = distinct !{!0, !1}
!1 = !{!"llvm.loop.isvectorized", i32 1}
!2 = distinct !{!2, !1}
!3 = distinct !{!3, !4}
!4 = !{!"llvm.loop.unroll.disable"}
!5 = distinct !{!5, !6, !1}
!6 = !{!"llvm.loop.unroll.runtime.disable"}
!7 = distinct !{!7, !1}
!8 = distinct !{!8, !1}
!9 = distinct !{!9, !4}
!10 = distinct !{!10, !1, !6}
!11 = !{!"branch_weights", i32 4, i32 12}
!12 = distinct !{!12, !1, !6}
!13 = distinct !{!13, !4}
!14 = distinct !{!14, !1, !6}
!15 = distinct !{!15, !1, !6}
!16 = distinct !{!16, !1, !6}
!17 = distinct !{!17, !1, !6}
!18 = distinct !{!18, !1, !6}
!19 = distinct !{!19, !1, !6}
!20 = distinct !{!20, !4}
!21 = distinct !{!21, !1, !6}
!22 = distinct !{!22, !4}
!23 = !{!"branch_weights", i32 49, i32 1}
