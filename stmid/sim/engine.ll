; stmid shipped IR {"made_by": {"llvmlite": "0.50.0", "numba": "0.68.1"}, "sources": {"engine.py": "60acc5ab39cd04c1e0c9e7f7129e065148ea8a9cab2c9318d93ba6318cabe4c3", "engine_layout.py": "3aa880080f81ded7eb30dddea3098d5234276cdc249d173291f2bcbcc5eecfed"}, "symbol": "cfunc._ZN5stmid3sim6engine10_step_runsB2v1B56c8tJTIeFIjxB2IKSgI4CrvQCk0Z4yRYcWsBAg6cJqBrMeIZJFEGM0QQAE10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a"}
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
  %.4251077.not = icmp slt i64 %.63, 1
  br i1 %.4251077.not, label %common.ret, label %B472.endif.lr.ph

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
  %storemerge706 = add i64 %0, 2
  %invariant.gep = getelementptr double, ptr %arg.f0, i64 %.55
  %1 = getelementptr double, ptr %arg.scratch, i64 %.262
  %.1446 = fneg double %.186
  %storemerge710 = lshr exact i64 %.312, 3
  %.1721 = icmp slt i64 %.55, -1
  %..320 = select i1 %.1721, i64 0, i64 %.262
  %.1973 = add nsw i64 %.57, 1
  %2 = tail call i64 @llvm.smax.i64(i64 %.57, i64 -1)
  %storemerge711 = add i64 %2, 1
  %const_mat510 = add i64 %const, 3
  %3 = getelementptr double, ptr %arg.scratch, i64 %.327
  %4 = getelementptr double, ptr %3, i64 %.55
  %5 = getelementptr double, ptr %arg.scratch, i64 %.333
  %.3196 = fneg double %.188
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
  %smin = tail call i64 @llvm.smin.i64(i64 %storemerge706, i64 1)
  %16 = sub i64 %15, %smin
  %17 = sub i64 %arg.scratch147, %arg.f0148
  %18 = mul i64 %.263, -8
  %const_mat = add i64 %const, -12
  %n.vec158 = and i64 %.55, %const_mat
  %n.vec174 = and i64 %.55, %const
  %n.vec120 = and i64 %16, -16
  %ind.end145 = sub i64 %storemerge706, %n.vec120
  %n.vec136 = and i64 %16, -4
  %19 = sub i64 %storemerge706, %n.vec136
  %n.vec73 = and i64 %storemerge711, -16
  %ind.end = and i64 %storemerge711, 15
  %ind.end107 = sub i64 %.1973, %n.vec73
  %n.vec96 = and i64 %storemerge711, -4
  %20 = and i64 %storemerge711, 3
  %21 = sub i64 %.1973, %n.vec96
  %min.iters.check43 = icmp ult i64 %.55, 4
  %22 = add i64 %11, 159
  %diff.check41 = icmp ult i64 %22, 128
  %or.cond184 = select i1 %min.iters.check43, i1 true, i1 %diff.check41
  %const_mat509 = add i64 %const, -12
  %n.vec48 = and i64 %.55, %const_mat509
  %n.vec59 = and i64 %.55, %const
  %min.iters.check = icmp ult i64 %.61, 4
  %diff.check = icmp ult i64 %9, 32
  %or.cond185 = select i1 %min.iters.check, i1 true, i1 %diff.check
  %n.vec = and i64 %.61, %const
  %xtraiter203 = and i64 %.61, 3
  %scevgep227 = getelementptr i8, ptr %arg.f0, i64 96
  %23 = shl i64 %.263, 3
  %scevgep261 = getelementptr i8, ptr %arg.f0, i64 32
  %24 = shl i64 %.55, 3
  %25 = add i64 %24, 112
  %scevgep279 = getelementptr i8, ptr %arg.scratch, i64 %25
  %26 = add i64 %24, 96
  %scevgep287 = getelementptr i8, ptr %arg.f0, i64 %26
  %27 = add i64 %.57, %.55
  %28 = shl i64 %27, 3
  %29 = add i64 %28, 40
  %30 = lshr i64 %.270, 3
  %31 = shl i64 %30, 7
  %32 = sub i64 %29, %31
  %scevgep312 = getelementptr i8, ptr %arg.scratch, i64 %32
  %scevgep317 = getelementptr i8, ptr %arg.mech, i64 56
  %33 = mul i64 %30, -64
  %34 = lshr i64 %storemerge711, 4
  %35 = mul nsw i64 %34, -16
  %36 = shl i64 %.57, 3
  %37 = add i64 %36, %24
  %scevgep332 = getelementptr i8, ptr %arg.scratch, i64 %37
  %38 = lshr i64 %storemerge711, 2
  %39 = mul nsw i64 %38, -4
  %scevgep350 = getelementptr i8, ptr %arg.scratch, i64 %28
  %40 = add i64 %24, 16
  %scevgep356 = getelementptr i8, ptr %arg.scratch, i64 %40
  %41 = add i64 %28, 128
  %scevgep369 = getelementptr i8, ptr %arg.scratch, i64 %41
  %42 = lshr i64 %.55, 2
  %43 = trunc i64 %42 to i61
  %44 = zext i61 %43 to i64
  %45 = mul nsw i64 %44, -4
  %46 = add i64 %28, 88
  %scevgep405 = getelementptr i8, ptr %arg.scratch, i64 %46
  %47 = add i64 %.59, -1
  %48 = shl i64 %30, 6
  %49 = sub i64 %46, %48
  %scevgep428 = getelementptr i8, ptr %arg.scratch, i64 %49
  %50 = shl i64 %.55, 4
  %51 = shl i64 %.57, 3
  %52 = add i64 %50, %51
  %53 = add i64 %52, 88
  %scevgep444 = getelementptr i8, ptr %arg.scratch, i64 %53
  %54 = add i64 %28, 56
  %55 = shl i64 %30, 6
  %56 = sub i64 %54, %55
  %scevgep460 = getelementptr i8, ptr %arg.scratch, i64 %56
  %scevgep476 = getelementptr i8, ptr %arg.rows_im, i64 24
  %57 = shl i64 %.59, 3
  %scevgep486 = getelementptr i8, ptr %arg.rows_re, i64 24
  %58 = add i64 %28, 32
  %59 = shl i64 %30, 6
  %60 = sub i64 %58, %59
  %scevgep506 = getelementptr i8, ptr %arg.scratch, i64 %60
  br label %B472.endif

B812:                                             ; preds = %B812.preheader219, %B812
  %.636730732 = phi i64 [ %.643.7, %B812 ], [ %.636730732.unr, %B812.preheader219 ]
  %61 = shl i64 %.636730732, 3
  %scevgep265 = getelementptr i8, ptr %lsr.iv262, i64 %61
  %scevgep266 = getelementptr i8, ptr %scevgep265, i64 -32
  %.674 = load double, ptr %scevgep266, align 8
  %62 = shl i64 %.636730732, 3
  %sunkaddr = mul i64 %.636730732, 8
  %sunkaddr511 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr
  store double %.674, ptr %sunkaddr511, align 8
  %scevgep269 = getelementptr i8, ptr %lsr.iv262, i64 %62
  %scevgep270 = getelementptr i8, ptr %scevgep269, i64 -24
  %.674.1 = load double, ptr %scevgep270, align 8
  %63 = shl i64 %.636730732, 3
  %sunkaddr512 = mul i64 %.636730732, 8
  %sunkaddr513 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr512
  %sunkaddr514 = getelementptr i8, ptr %sunkaddr513, i64 8
  store double %.674.1, ptr %sunkaddr514, align 8
  %scevgep271 = getelementptr i8, ptr %lsr.iv262, i64 %63
  %scevgep272 = getelementptr i8, ptr %scevgep271, i64 -16
  %.674.2 = load double, ptr %scevgep272, align 8
  %64 = shl i64 %.636730732, 3
  %sunkaddr515 = mul i64 %.636730732, 8
  %sunkaddr516 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr515
  %sunkaddr517 = getelementptr i8, ptr %sunkaddr516, i64 16
  store double %.674.2, ptr %sunkaddr517, align 8
  %scevgep273 = getelementptr i8, ptr %lsr.iv262, i64 %64
  %scevgep274 = getelementptr i8, ptr %scevgep273, i64 -8
  %.674.3 = load double, ptr %scevgep274, align 8
  %65 = shl i64 %.636730732, 3
  %sunkaddr518 = mul i64 %.636730732, 8
  %sunkaddr519 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr518
  %sunkaddr520 = getelementptr i8, ptr %sunkaddr519, i64 24
  store double %.674.3, ptr %sunkaddr520, align 8
  %scevgep264 = getelementptr i8, ptr %lsr.iv262, i64 %65
  %.674.4 = load double, ptr %scevgep264, align 8
  %66 = shl i64 %.636730732, 3
  %sunkaddr521 = mul i64 %.636730732, 8
  %sunkaddr522 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr521
  %sunkaddr523 = getelementptr i8, ptr %sunkaddr522, i64 32
  store double %.674.4, ptr %sunkaddr523, align 8
  %scevgep277 = getelementptr i8, ptr %lsr.iv262, i64 %66
  %scevgep278 = getelementptr i8, ptr %scevgep277, i64 8
  %.674.5 = load double, ptr %scevgep278, align 8
  %67 = shl i64 %.636730732, 3
  %sunkaddr524 = mul i64 %.636730732, 8
  %sunkaddr525 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr524
  %sunkaddr526 = getelementptr i8, ptr %sunkaddr525, i64 40
  store double %.674.5, ptr %sunkaddr526, align 8
  %scevgep275 = getelementptr i8, ptr %lsr.iv262, i64 %67
  %scevgep276 = getelementptr i8, ptr %scevgep275, i64 16
  %.674.6 = load double, ptr %scevgep276, align 8
  %68 = shl i64 %.636730732, 3
  %sunkaddr527 = mul i64 %.636730732, 8
  %sunkaddr528 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr527
  %sunkaddr529 = getelementptr i8, ptr %sunkaddr528, i64 48
  store double %.674.6, ptr %sunkaddr529, align 8
  %.643.7 = add nuw nsw i64 %.636730732, 8
  %scevgep267 = getelementptr i8, ptr %lsr.iv262, i64 %68
  %scevgep268 = getelementptr i8, ptr %scevgep267, i64 24
  %.674.7 = load double, ptr %scevgep268, align 8
  %sunkaddr530 = mul i64 %.636730732, 8
  %sunkaddr531 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr530
  %sunkaddr532 = getelementptr i8, ptr %sunkaddr531, i64 56
  store double %.674.7, ptr %sunkaddr532, align 8
  %exitcond.not.7 = icmp eq i64 %.55, %.643.7
  br i1 %exitcond.not.7, label %B856.endif, label %B812, !llvm.loop !0

B894:                                             ; preds = %B894.preheader, %B894
  %lsr.iv304 = phi i64 [ %160, %B894.preheader ], [ %lsr.iv.next305, %B894 ]
  %lsr.iv301 = phi i64 [ %158, %B894.preheader ], [ %lsr.iv.next302, %B894 ]
  %scevgep309 = getelementptr i8, ptr %lsr.iv307, i64 %lsr.iv304
  %.812 = load double, ptr %scevgep309, align 8
  %sunkaddr533 = getelementptr i8, ptr %arg.scratch, i64 %lsr.iv304
  %sunkaddr534 = getelementptr i8, ptr %sunkaddr533, i64 16
  store double %.812, ptr %sunkaddr534, align 8
  %lsr.iv.next302 = add i64 %lsr.iv301, -1
  %lsr.iv.next305 = add i64 %lsr.iv304, 8
  %.766 = icmp sgt i64 %lsr.iv.next302, 1
  br i1 %.766, label %B894, label %B944.endif, !llvm.loop !2

B1002:                                            ; preds = %B1002.lr.ph, %B3992
  %sig_end.2.1949 = phi i64 [ 0, %B1002.lr.ph ], [ %sig_end.3.2, %B3992 ]
  %sig_start.3.1948 = phi i64 [ 0, %B1002.lr.ph ], [ %sig_start.2.2, %B3992 ]
  %kb.4.1947 = phi i64 [ 0, %B1002.lr.ph ], [ %kb.5.2, %B3992 ]
  %b.3.1946 = phi i64 [ 0, %B1002.lr.ph ], [ %b.4.2, %B3992 ]
  %nv.2.1945 = phi double [ 0.000000e+00, %B1002.lr.ph ], [ %.3170, %B3992 ]
  %v.2.1944 = phi double [ %.194, %B1002.lr.ph ], [ %"$phi4108.2.2.2", %B3992 ]
  %s.2.1943 = phi double [ %.470, %B1002.lr.ph ], [ %.1499, %B3992 ]
  %.935835940 = phi i64 [ 0, %B1002.lr.ph ], [ %.942, %B3992 ]
  %.942 = add nuw nsw i64 %.935835940, 1
  %.982 = icmp eq i64 %.935835940, %sig_end.2.1949
  br i1 %.982, label %B1016.endif.endif, label %B1294

B1102:                                            ; preds = %B1102.preheader, %B1216.1
  %lsr.iv314 = phi ptr [ %scevgep313, %B1102.preheader ], [ %scevgep315, %B1216.1 ]
  %lsr.iv310 = phi i64 [ %163, %B1102.preheader ], [ %lsr.iv.next311, %B1216.1 ]
  %.1121743745 = phi i64 [ %72, %B1216.1 ], [ %.1121743745.unr, %B1102.preheader ]
  %69 = icmp sgt i64 %.518, 1
  %.1177 = icmp slt i64 %.1121743745, %.518
  %or.cond = select i1 %69, i1 %.1177, i1 false
  %.1180 = sitofp i64 %.1121743745 to double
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
  %70 = icmp sgt i64 %.518, 1
  %.1198 = fmul double %.479, %env.2.4
  %.1204 = fmul double %.488, %.1180
  %.1205 = tail call double @llvm.sin.f64(double %.1204)
  %.1206 = fmul double %.1205, %.1198
  %scevgep316 = getelementptr i8, ptr %lsr.iv314, i64 -8
  store double %.1206, ptr %scevgep316, align 8
  %71 = add i64 %.1121743745, 1
  %.1177.1 = icmp slt i64 %71, %.518
  %or.cond.1 = select i1 %70, i1 %.1177.1, i1 false
  %.1180.1 = sitofp i64 %71 to double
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
  store double %.1206.1, ptr %lsr.iv314, align 8
  %lsr.iv.next311 = add i64 %lsr.iv310, -2
  %scevgep315 = getelementptr i8, ptr %lsr.iv314, i64 16
  %.1115.1 = icmp sgt i64 %lsr.iv.next311, 2
  %72 = add i64 %71, 1
  br i1 %.1115.1, label %B1102, label %B1294

B1294:                                            ; preds = %B1102.prol.loopexit, %B1016.endif.endif, %B1216.1, %B1002
  %sig_start.2.2 = phi i64 [ %sig_start.3.1948, %B1002 ], [ %sig_end.2.1949, %B1216.1 ], [ %sig_end.2.1949, %B1016.endif.endif ], [ %sig_end.2.1949, %B1102.prol.loopexit ]
  %sig_end.3.2 = phi i64 [ %sig_end.2.1949, %B1002 ], [ %.13.i, %B1216.1 ], [ %.13.i, %B1016.endif.endif ], [ %.13.i, %B1102.prol.loopexit ]
  %73 = icmp eq i64 %.510, 0
  %74 = icmp eq i64 %.65, 0
  %.1228 = add nsw i64 %.935835940, %.339
  %.1230 = sub i64 %.1228, %sig_start.2.2
  %.1232 = getelementptr double, ptr %arg.scratch, i64 %.1230
  %.1233 = load double, ptr %.1232, align 8
  %.1241 = fadd double %.192, %.1233
  %spec.select = select i1 %73, double %.192, double %.1241
  %spec.select704 = select i1 %73, double %.1233, double 0.000000e+00
  %.1390 = fmul double %.120, %v.2.1944
  br i1 %74, label %B1556, label %B1438.endif

B1498:                                            ; preds = %B1438.endif
  %.1363 = tail call double @llvm.log.f64(double %"$phi1438.2.2.2")
  %.1367 = fadd double %.122, %.1363
  %sunkaddr535 = mul i64 %.5.i, 8
  %sunkaddr536 = getelementptr i8, ptr %arg.log_table, i64 %sunkaddr535
  store double %.1367, ptr %sunkaddr536, align 8
  br label %B1628

B1556:                                            ; preds = %B1294
  %.1395 = fcmp ogt double %.1390, 1.000000e+00
  %"$phi1606.4.2.3" = select i1 %.1395, double %.1390, double 1.000000e+00
  %.1413 = tail call double @llvm.log.f64(double %"$phi1606.4.2.3")
  %.1419 = fadd double %.122, %.1413
  br label %B1628

B1628:                                            ; preds = %B1498, %B1438.endif, %B1556
  %y.4.2 = phi double [ %.1419, %B1556 ], [ %.1356, %B1438.endif ], [ %.1367, %B1498 ]
  %75 = icmp slt i64 %.312, 1
  %.1425 = fsub double %spec.select, %y.4.2
  %.1433 = fmul double %.128, %.1425
  %.1435 = fadd double %s.2.1943, %.1433
  %.1437 = fmul double %.126, %.1435
  %.1439 = fadd double %spec.select704, %.1437
  %.1448 = fcmp ogt double %.1439, %.1446
  %"$phi1700.2.2.2" = select i1 %.1448, double %.1439, double %.1446
  %.1472 = fcmp olt double %"$phi1700.2.2.2", %.186
  %"$phi1720.2.2.2" = select i1 %.1472, double %"$phi1700.2.2.2", double %.186
  %.1495 = fmul double %.184, %.1425
  %.1499 = fadd double %s.2.1943, %.1495
  %sunkaddr609 = mul i64 %.55, 8
  %sunkaddr610 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr609
  %sunkaddr611 = getelementptr i8, ptr %sunkaddr610, i64 16
  store double %"$phi1720.2.2.2", ptr %sunkaddr611, align 8
  %sunkaddr537 = mul i64 %.263, 8
  %sunkaddr538 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr537
  %.1515 = load double, ptr %sunkaddr538, align 8
  %sunkaddr539 = mul i64 %.263, 8
  %sunkaddr540 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr539
  %sunkaddr541 = getelementptr i8, ptr %sunkaddr540, i64 8
  %.1522 = load double, ptr %sunkaddr541, align 8
  %sunkaddr542 = mul i64 %.55, 8
  %sunkaddr543 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr542
  store double %.1515, ptr %sunkaddr543, align 8
  %sunkaddr544 = mul i64 %.55, 8
  %sunkaddr545 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr544
  %sunkaddr546 = getelementptr i8, ptr %sunkaddr545, i64 8
  store double %.1522, ptr %sunkaddr546, align 8
  br i1 %75, label %B2428.endif, label %B1874.endif.preheader

B1874.endif.preheader:                            ; preds = %B1628
  br label %B1874.endif

B1946:                                            ; preds = %B1946.preheader, %B1946
  %lsr.iv320 = phi ptr [ %lsr.iv318, %B1946.preheader ], [ %scevgep321, %B1946 ]
  %t7.2.3762 = phi double [ %.1878, %B1946 ], [ 0.000000e+00, %B1946.preheader ]
  %t6.2.3761 = phi double [ %.1869, %B1946 ], [ 0.000000e+00, %B1946.preheader ]
  %t5.2.3760 = phi double [ %.1860, %B1946 ], [ 0.000000e+00, %B1946.preheader ]
  %t4.2.3759 = phi double [ %.1851, %B1946 ], [ 0.000000e+00, %B1946.preheader ]
  %t3.2.3758 = phi double [ %.1842, %B1946 ], [ 0.000000e+00, %B1946.preheader ]
  %t2.2.3757 = phi double [ %.1833, %B1946 ], [ 0.000000e+00, %B1946.preheader ]
  %t1.2.3756 = phi double [ %.1824, %B1946 ], [ 0.000000e+00, %B1946.preheader ]
  %t0.2.3755 = phi double [ %.1815, %B1946 ], [ 0.000000e+00, %B1946.preheader ]
  %.1769751753 = phi i64 [ %.1776, %B1946 ], [ 0, %B1946.preheader ]
  %.1776 = add nuw nsw i64 %.1769751753, 1
  %76 = shl i64 %.1769751753, 3
  %scevgep329 = getelementptr i8, ptr %arg.scratch, i64 %76
  %.1805 = load double, ptr %scevgep329, align 8
  %scevgep328 = getelementptr i8, ptr %lsr.iv320, i64 -56
  %.1812 = load double, ptr %scevgep328, align 8
  %.1813 = fmul double %.1805, %.1812
  %.1815 = fadd double %t0.2.3755, %.1813
  %scevgep327 = getelementptr i8, ptr %lsr.iv320, i64 -48
  %.1821 = load double, ptr %scevgep327, align 8
  %.1822 = fmul double %.1805, %.1821
  %.1824 = fadd double %t1.2.3756, %.1822
  %scevgep326 = getelementptr i8, ptr %lsr.iv320, i64 -40
  %.1830 = load double, ptr %scevgep326, align 8
  %.1831 = fmul double %.1805, %.1830
  %.1833 = fadd double %t2.2.3757, %.1831
  %scevgep325 = getelementptr i8, ptr %lsr.iv320, i64 -32
  %.1839 = load double, ptr %scevgep325, align 8
  %.1840 = fmul double %.1805, %.1839
  %.1842 = fadd double %t3.2.3758, %.1840
  %scevgep324 = getelementptr i8, ptr %lsr.iv320, i64 -24
  %.1848 = load double, ptr %scevgep324, align 8
  %.1849 = fmul double %.1805, %.1848
  %.1851 = fadd double %t4.2.3759, %.1849
  %scevgep323 = getelementptr i8, ptr %lsr.iv320, i64 -16
  %.1857 = load double, ptr %scevgep323, align 8
  %.1858 = fmul double %.1805, %.1857
  %.1860 = fadd double %t5.2.3760, %.1858
  %scevgep322 = getelementptr i8, ptr %lsr.iv320, i64 -8
  %.1866 = load double, ptr %scevgep322, align 8
  %.1867 = fmul double %.1805, %.1866
  %.1869 = fadd double %t6.2.3761, %.1867
  %.1875 = load double, ptr %lsr.iv320, align 8
  %.1876 = fmul double %.1805, %.1875
  %.1878 = fadd double %t7.2.3762, %.1876
  %scevgep321 = getelementptr i8, ptr %lsr.iv320, i64 %33
  %exitcond1285.not = icmp eq i64 %..320, %.1776
  br i1 %exitcond1285.not, label %B2254, label %B1946

B2254:                                            ; preds = %B1946, %B1874.endif
  %t0.2.3.lcssa = phi double [ 0.000000e+00, %B1874.endif ], [ %.1815, %B1946 ]
  %t1.2.3.lcssa = phi double [ 0.000000e+00, %B1874.endif ], [ %.1824, %B1946 ]
  %t2.2.3.lcssa = phi double [ 0.000000e+00, %B1874.endif ], [ %.1833, %B1946 ]
  %t3.2.3.lcssa = phi double [ 0.000000e+00, %B1874.endif ], [ %.1842, %B1946 ]
  %t4.2.3.lcssa = phi double [ 0.000000e+00, %B1874.endif ], [ %.1851, %B1946 ]
  %t5.2.3.lcssa = phi double [ 0.000000e+00, %B1874.endif ], [ %.1860, %B1946 ]
  %t6.2.3.lcssa = phi double [ 0.000000e+00, %B1874.endif ], [ %.1869, %B1946 ]
  %t7.2.3.lcssa = phi double [ 0.000000e+00, %B1874.endif ], [ %.1878, %B1946 ]
  %gep1306 = getelementptr double, ptr %3, i64 %.1623774780
  store double %t0.2.3.lcssa, ptr %gep1306, align 8
  %.1901 = getelementptr i8, ptr %gep1306, i64 8
  store double %t1.2.3.lcssa, ptr %.1901, align 8
  %.1911 = getelementptr i8, ptr %gep1306, i64 16
  store double %t2.2.3.lcssa, ptr %.1911, align 8
  %.1921 = getelementptr i8, ptr %gep1306, i64 24
  store double %t3.2.3.lcssa, ptr %.1921, align 8
  %.1931 = getelementptr i8, ptr %gep1306, i64 32
  store double %t4.2.3.lcssa, ptr %.1931, align 8
  %.1941 = getelementptr i8, ptr %gep1306, i64 40
  store double %t5.2.3.lcssa, ptr %.1941, align 8
  %.1951 = getelementptr i8, ptr %gep1306, i64 48
  store double %t6.2.3.lcssa, ptr %.1951, align 8
  %.1963 = getelementptr i8, ptr %gep1306, i64 56
  store double %t7.2.3.lcssa, ptr %.1963, align 8
  %scevgep319 = getelementptr i8, ptr %lsr.iv318, i64 64
  %.1617 = icmp sgt i64 %.1616773781, 1
  br i1 %.1617, label %B1874.endif, label %B2428.endif

B2470:                                            ; preds = %B2470.preheader, %B2470
  %lsr.iv358 = phi ptr [ %scevgep357, %B2470.preheader ], [ %scevgep359, %B2470 ]
  %lsr.iv354 = phi i64 [ %188, %B2470.preheader ], [ %lsr.iv.next355, %B2470 ]
  %scevgep360 = getelementptr i8, ptr %lsr.iv358, i64 -8
  %.2096 = load double, ptr %scevgep360, align 8
  store double %.2096, ptr %lsr.iv358, align 8
  %lsr.iv.next355 = add nsw i64 %lsr.iv354, -1
  %scevgep359 = getelementptr i8, ptr %lsr.iv358, i64 -8
  %.2053 = icmp samesign ugt i64 %lsr.iv.next355, 1
  br i1 %.2053, label %B2470, label %B2514.endif, !llvm.loop !3

B2546:                                            ; preds = %B2546.preheader217, %B2546
  %.2193794796 = phi i64 [ %.2200.7, %B2546 ], [ %.2193794796.unr, %B2546.preheader217 ]
  %77 = shl i64 %.2193794796, 3
  %scevgep417 = getelementptr i8, ptr %scevgep405, i64 %77
  %scevgep418 = getelementptr i8, ptr %scevgep417, i64 -56
  %.2229 = load double, ptr %scevgep418, align 8
  %78 = shl i64 %.2193794796, 3
  %sunkaddr547 = mul i64 %.2193794796, 8
  %sunkaddr548 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr547
  store double %.2229, ptr %sunkaddr548, align 8
  %scevgep419 = getelementptr i8, ptr %scevgep405, i64 %78
  %scevgep420 = getelementptr i8, ptr %scevgep419, i64 -48
  %.2229.1 = load double, ptr %scevgep420, align 8
  %79 = shl i64 %.2193794796, 3
  %sunkaddr549 = mul i64 %.2193794796, 8
  %sunkaddr550 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr549
  %sunkaddr551 = getelementptr i8, ptr %sunkaddr550, i64 8
  store double %.2229.1, ptr %sunkaddr551, align 8
  %scevgep415 = getelementptr i8, ptr %scevgep405, i64 %79
  %scevgep416 = getelementptr i8, ptr %scevgep415, i64 -40
  %.2229.2 = load double, ptr %scevgep416, align 8
  %80 = shl i64 %.2193794796, 3
  %sunkaddr552 = mul i64 %.2193794796, 8
  %sunkaddr553 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr552
  %sunkaddr554 = getelementptr i8, ptr %sunkaddr553, i64 16
  store double %.2229.2, ptr %sunkaddr554, align 8
  %scevgep413 = getelementptr i8, ptr %scevgep405, i64 %80
  %scevgep414 = getelementptr i8, ptr %scevgep413, i64 -32
  %.2229.3 = load double, ptr %scevgep414, align 8
  %81 = shl i64 %.2193794796, 3
  %sunkaddr555 = mul i64 %.2193794796, 8
  %sunkaddr556 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr555
  %sunkaddr557 = getelementptr i8, ptr %sunkaddr556, i64 24
  store double %.2229.3, ptr %sunkaddr557, align 8
  %scevgep411 = getelementptr i8, ptr %scevgep405, i64 %81
  %scevgep412 = getelementptr i8, ptr %scevgep411, i64 -24
  %.2229.4 = load double, ptr %scevgep412, align 8
  %82 = shl i64 %.2193794796, 3
  %sunkaddr558 = mul i64 %.2193794796, 8
  %sunkaddr559 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr558
  %sunkaddr560 = getelementptr i8, ptr %sunkaddr559, i64 32
  store double %.2229.4, ptr %sunkaddr560, align 8
  %scevgep409 = getelementptr i8, ptr %scevgep405, i64 %82
  %scevgep410 = getelementptr i8, ptr %scevgep409, i64 -16
  %.2229.5 = load double, ptr %scevgep410, align 8
  %83 = shl i64 %.2193794796, 3
  %sunkaddr561 = mul i64 %.2193794796, 8
  %sunkaddr562 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr561
  %sunkaddr563 = getelementptr i8, ptr %sunkaddr562, i64 40
  store double %.2229.5, ptr %sunkaddr563, align 8
  %scevgep407 = getelementptr i8, ptr %scevgep405, i64 %83
  %scevgep408 = getelementptr i8, ptr %scevgep407, i64 -8
  %.2229.6 = load double, ptr %scevgep408, align 8
  %84 = shl i64 %.2193794796, 3
  %sunkaddr564 = mul i64 %.2193794796, 8
  %sunkaddr565 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr564
  %sunkaddr566 = getelementptr i8, ptr %sunkaddr565, i64 48
  store double %.2229.6, ptr %sunkaddr566, align 8
  %.2200.7 = add nuw nsw i64 %.2193794796, 8
  %scevgep406 = getelementptr i8, ptr %scevgep405, i64 %84
  %.2229.7 = load double, ptr %scevgep406, align 8
  %sunkaddr567 = mul i64 %.2193794796, 8
  %sunkaddr568 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr567
  %sunkaddr569 = getelementptr i8, ptr %sunkaddr568, i64 56
  store double %.2229.7, ptr %sunkaddr569, align 8
  %exitcond1289.not.7 = icmp eq i64 %.55, %.2200.7
  br i1 %exitcond1289.not.7, label %B2584.endif, label %B2546, !llvm.loop !5

B2668:                                            ; preds = %B2668.outer, %B2722
  %log_peak.2.2805 = phi double [ %log_peak.3.3, %B2722 ], [ %log_peak.2.2805.ph, %B2668.outer ]
  %.2342801803 = phi i64 [ %.2349, %B2722 ], [ %.2342801803.ph, %B2668.outer ]
  %.2349 = add i64 %.2342801803, 1
  %85 = shl i64 %.2342801803, 3
  %scevgep421 = getelementptr i8, ptr %4, i64 %85
  %.2380 = load double, ptr %scevgep421, align 8
  %.2382 = fadd double %.2245, %.2380
  %.2388 = fcmp uno double %.2382, 0.000000e+00
  br i1 %.2388, label %B4119.thread, label %B2722

B2722:                                            ; preds = %B2668
  %.2410 = fcmp ogt double %.2382, %log_peak.2.2805
  %log_peak.3.3 = select i1 %.2410, double %.2382, double %log_peak.2.2805
  %exitcond1290.not = icmp eq i64 %.59, %.2349
  br i1 %exitcond1290.not, label %B2740, label %B2668

B2740:                                            ; preds = %B2722
  br i1 %bad.2.2806.ph, label %B2796, label %B2744

B2744:                                            ; preds = %B2584.endif, %B2740
  %log_peak.2.2.lcssa1297 = phi double [ %log_peak.3.3, %B2740 ], [ 0xFFF0000000000000, %B2584.endif ]
  %.2441 = fcmp ugt double %log_peak.2.2.lcssa1297, %.190
  br i1 %.2441, label %B2796, label %B2810.endif

B2796:                                            ; preds = %B2744, %B2740, %B4119.thread
  %"$phi2796.2.2.1" = phi double [ 0x7FF8000000000000, %B4119.thread ], [ %log_peak.2.2.lcssa1297, %B2744 ], [ 0x7FF8000000000000, %B2740 ]
  %.2488 = getelementptr i64, ptr %arg.crash_at, i64 %.4319721094
  store i64 %.935835940, ptr %.2488, align 8
  %.2511 = getelementptr double, ptr %arg.crash_peak, i64 %.4319721094
  store double %"$phi2796.2.2.1", ptr %.2511, align 8
  br label %B4114

B2842:                                            ; preds = %B2842.preheader216, %B2842
  %.2608812814 = phi i64 [ %.2615.7, %B2842 ], [ %.2608812814.unr, %B2842.preheader216 ]
  %86 = shl i64 %.2608812814, 3
  %scevgep456 = getelementptr i8, ptr %scevgep444, i64 %86
  %scevgep457 = getelementptr i8, ptr %scevgep456, i64 -56
  %.2646 = load double, ptr %scevgep457, align 8
  %.2648 = fadd double %.2245, %.2646
  %.2649 = tail call double @llvm.exp.f64(double %.2648)
  %87 = shl i64 %.2608812814, 3
  %scevgep440 = getelementptr i8, ptr %scevgep428, i64 %87
  %scevgep441 = getelementptr i8, ptr %scevgep440, i64 -56
  store double %.2649, ptr %scevgep441, align 8
  %scevgep458 = getelementptr i8, ptr %scevgep444, i64 %87
  %scevgep459 = getelementptr i8, ptr %scevgep458, i64 -48
  %.2646.1 = load double, ptr %scevgep459, align 8
  %.2648.1 = fadd double %.2245, %.2646.1
  %.2649.1 = tail call double @llvm.exp.f64(double %.2648.1)
  %88 = shl i64 %.2608812814, 3
  %scevgep442 = getelementptr i8, ptr %scevgep428, i64 %88
  %scevgep443 = getelementptr i8, ptr %scevgep442, i64 -48
  store double %.2649.1, ptr %scevgep443, align 8
  %scevgep454 = getelementptr i8, ptr %scevgep444, i64 %88
  %scevgep455 = getelementptr i8, ptr %scevgep454, i64 -40
  %.2646.2 = load double, ptr %scevgep455, align 8
  %.2648.2 = fadd double %.2245, %.2646.2
  %.2649.2 = tail call double @llvm.exp.f64(double %.2648.2)
  %89 = shl i64 %.2608812814, 3
  %scevgep438 = getelementptr i8, ptr %scevgep428, i64 %89
  %scevgep439 = getelementptr i8, ptr %scevgep438, i64 -40
  store double %.2649.2, ptr %scevgep439, align 8
  %scevgep452 = getelementptr i8, ptr %scevgep444, i64 %89
  %scevgep453 = getelementptr i8, ptr %scevgep452, i64 -32
  %.2646.3 = load double, ptr %scevgep453, align 8
  %.2648.3 = fadd double %.2245, %.2646.3
  %.2649.3 = tail call double @llvm.exp.f64(double %.2648.3)
  %90 = shl i64 %.2608812814, 3
  %scevgep436 = getelementptr i8, ptr %scevgep428, i64 %90
  %scevgep437 = getelementptr i8, ptr %scevgep436, i64 -32
  store double %.2649.3, ptr %scevgep437, align 8
  %scevgep450 = getelementptr i8, ptr %scevgep444, i64 %90
  %scevgep451 = getelementptr i8, ptr %scevgep450, i64 -24
  %.2646.4 = load double, ptr %scevgep451, align 8
  %.2648.4 = fadd double %.2245, %.2646.4
  %.2649.4 = tail call double @llvm.exp.f64(double %.2648.4)
  %91 = shl i64 %.2608812814, 3
  %scevgep434 = getelementptr i8, ptr %scevgep428, i64 %91
  %scevgep435 = getelementptr i8, ptr %scevgep434, i64 -24
  store double %.2649.4, ptr %scevgep435, align 8
  %scevgep448 = getelementptr i8, ptr %scevgep444, i64 %91
  %scevgep449 = getelementptr i8, ptr %scevgep448, i64 -16
  %.2646.5 = load double, ptr %scevgep449, align 8
  %.2648.5 = fadd double %.2245, %.2646.5
  %.2649.5 = tail call double @llvm.exp.f64(double %.2648.5)
  %92 = shl i64 %.2608812814, 3
  %scevgep432 = getelementptr i8, ptr %scevgep428, i64 %92
  %scevgep433 = getelementptr i8, ptr %scevgep432, i64 -16
  store double %.2649.5, ptr %scevgep433, align 8
  %scevgep446 = getelementptr i8, ptr %scevgep444, i64 %92
  %scevgep447 = getelementptr i8, ptr %scevgep446, i64 -8
  %.2646.6 = load double, ptr %scevgep447, align 8
  %.2648.6 = fadd double %.2245, %.2646.6
  %.2649.6 = tail call double @llvm.exp.f64(double %.2648.6)
  %93 = shl i64 %.2608812814, 3
  %scevgep430 = getelementptr i8, ptr %scevgep428, i64 %93
  %scevgep431 = getelementptr i8, ptr %scevgep430, i64 -8
  store double %.2649.6, ptr %scevgep431, align 8
  %.2615.7 = add nuw nsw i64 %.2608812814, 8
  %scevgep445 = getelementptr i8, ptr %scevgep444, i64 %93
  %.2646.7 = load double, ptr %scevgep445, align 8
  %.2648.7 = fadd double %.2245, %.2646.7
  %.2649.7 = tail call double @llvm.exp.f64(double %.2648.7)
  %94 = shl i64 %.2608812814, 3
  %scevgep429 = getelementptr i8, ptr %scevgep428, i64 %94
  store double %.2649.7, ptr %scevgep429, align 8
  %exitcond1291.not.7 = icmp eq i64 %.61, %.2615.7
  br i1 %exitcond1291.not.7, label %B2972.preheader, label %B2842, !llvm.loop !6

B2972.preheader:                                  ; preds = %B2842, %B2842.prol.loopexit, %middle.block
  %95 = icmp ult i64 %.61, 4
  br i1 %95, label %B2972.epil.preheader, label %B2972.preheader215

B2972.preheader215:                               ; preds = %B2972.preheader
  br label %B2972

B2972:                                            ; preds = %B2972.preheader215, %B2972
  %cim.2.2825 = phi double [ %.2823.3, %B2972 ], [ 0.000000e+00, %B2972.preheader215 ]
  %cre.2.2824 = phi double [ %.2811.3, %B2972 ], [ 0.000000e+00, %B2972.preheader215 ]
  %acc_v.2.2823 = phi double [ %.2799.3, %B2972 ], [ 0.000000e+00, %B2972.preheader215 ]
  %.2757819821 = phi i64 [ %.2764.3, %B2972 ], [ 0, %B2972.preheader215 ]
  %96 = shl i64 %.2757819821, 3
  %scevgep466 = getelementptr i8, ptr %scevgep460, i64 %96
  %scevgep467 = getelementptr i8, ptr %scevgep466, i64 -24
  %.2793 = load double, ptr %scevgep467, align 8
  %sunkaddr570 = mul i64 %.2757819821, 8
  %sunkaddr571 = getelementptr i8, ptr %arg.w_r, i64 %sunkaddr570
  %.2796 = load double, ptr %sunkaddr571, align 8
  %.2797 = fmul double %.2793, %.2796
  %.2799 = fadd double %acc_v.2.2823, %.2797
  %97 = shl i64 %.2757819821, 3
  %scevgep494 = getelementptr i8, ptr %lsr.iv487, i64 %97
  %scevgep495 = getelementptr i8, ptr %scevgep494, i64 -24
  %.2808 = load double, ptr %scevgep495, align 8
  %.2809 = fmul double %.2793, %.2808
  %.2811 = fadd double %cre.2.2824, %.2809
  %98 = shl i64 %.2757819821, 3
  %scevgep484 = getelementptr i8, ptr %lsr.iv477, i64 %98
  %scevgep485 = getelementptr i8, ptr %scevgep484, i64 -24
  %.2820 = load double, ptr %scevgep485, align 8
  %.2821 = fmul double %.2793, %.2820
  %.2823 = fadd double %cim.2.2825, %.2821
  %99 = shl i64 %.2757819821, 3
  %scevgep464 = getelementptr i8, ptr %scevgep460, i64 %99
  %scevgep465 = getelementptr i8, ptr %scevgep464, i64 -16
  %.2793.1 = load double, ptr %scevgep465, align 8
  %sunkaddr572 = mul i64 %.2757819821, 8
  %sunkaddr573 = getelementptr i8, ptr %arg.w_r, i64 %sunkaddr572
  %sunkaddr574 = getelementptr i8, ptr %sunkaddr573, i64 8
  %.2796.1 = load double, ptr %sunkaddr574, align 8
  %.2797.1 = fmul double %.2793.1, %.2796.1
  %.2799.1 = fadd double %.2799, %.2797.1
  %100 = shl i64 %.2757819821, 3
  %scevgep492 = getelementptr i8, ptr %lsr.iv487, i64 %100
  %scevgep493 = getelementptr i8, ptr %scevgep492, i64 -16
  %.2808.1 = load double, ptr %scevgep493, align 8
  %.2809.1 = fmul double %.2793.1, %.2808.1
  %.2811.1 = fadd double %.2811, %.2809.1
  %101 = shl i64 %.2757819821, 3
  %scevgep482 = getelementptr i8, ptr %lsr.iv477, i64 %101
  %scevgep483 = getelementptr i8, ptr %scevgep482, i64 -16
  %.2820.1 = load double, ptr %scevgep483, align 8
  %.2821.1 = fmul double %.2793.1, %.2820.1
  %.2823.1 = fadd double %.2823, %.2821.1
  %102 = shl i64 %.2757819821, 3
  %scevgep462 = getelementptr i8, ptr %scevgep460, i64 %102
  %scevgep463 = getelementptr i8, ptr %scevgep462, i64 -8
  %.2793.2 = load double, ptr %scevgep463, align 8
  %sunkaddr575 = mul i64 %.2757819821, 8
  %sunkaddr576 = getelementptr i8, ptr %arg.w_r, i64 %sunkaddr575
  %sunkaddr577 = getelementptr i8, ptr %sunkaddr576, i64 16
  %.2796.2 = load double, ptr %sunkaddr577, align 8
  %.2797.2 = fmul double %.2793.2, %.2796.2
  %.2799.2 = fadd double %.2799.1, %.2797.2
  %103 = shl i64 %.2757819821, 3
  %scevgep490 = getelementptr i8, ptr %lsr.iv487, i64 %103
  %scevgep491 = getelementptr i8, ptr %scevgep490, i64 -8
  %.2808.2 = load double, ptr %scevgep491, align 8
  %.2809.2 = fmul double %.2793.2, %.2808.2
  %.2811.2 = fadd double %.2811.1, %.2809.2
  %104 = shl i64 %.2757819821, 3
  %scevgep480 = getelementptr i8, ptr %lsr.iv477, i64 %104
  %scevgep481 = getelementptr i8, ptr %scevgep480, i64 -8
  %.2820.2 = load double, ptr %scevgep481, align 8
  %.2821.2 = fmul double %.2793.2, %.2820.2
  %.2823.2 = fadd double %.2823.1, %.2821.2
  %.2764.3 = add nuw i64 %.2757819821, 4
  %105 = shl i64 %.2757819821, 3
  %scevgep461 = getelementptr i8, ptr %scevgep460, i64 %105
  %.2793.3 = load double, ptr %scevgep461, align 8
  %sunkaddr578 = mul i64 %.2757819821, 8
  %sunkaddr579 = getelementptr i8, ptr %arg.w_r, i64 %sunkaddr578
  %sunkaddr580 = getelementptr i8, ptr %sunkaddr579, i64 24
  %.2796.3 = load double, ptr %sunkaddr580, align 8
  %.2797.3 = fmul double %.2793.3, %.2796.3
  %.2799.3 = fadd double %.2799.2, %.2797.3
  %106 = shl i64 %.2757819821, 3
  %scevgep489 = getelementptr i8, ptr %lsr.iv487, i64 %106
  %.2808.3 = load double, ptr %scevgep489, align 8
  %.2809.3 = fmul double %.2793.3, %.2808.3
  %.2811.3 = fadd double %.2811.2, %.2809.3
  %107 = shl i64 %.2757819821, 3
  %scevgep479 = getelementptr i8, ptr %lsr.iv477, i64 %107
  %.2820.3 = load double, ptr %scevgep479, align 8
  %.2821.3 = fmul double %.2793.3, %.2820.3
  %.2823.3 = fadd double %.2823.2, %.2821.3
  %niter.ncmp.3 = icmp eq i64 %n.vec, %.2764.3
  br i1 %niter.ncmp.3, label %B3106.loopexit.unr-lcssa, label %B2972

B3106.loopexit.unr-lcssa:                         ; preds = %B2972
  %108 = icmp eq i64 %xtraiter203, 0
  br i1 %108, label %B3106, label %B2972.epil.preheader

B2972.epil.preheader:                             ; preds = %B3106.loopexit.unr-lcssa, %B2972.preheader
  %cim.2.2825.epil.init = phi double [ 0.000000e+00, %B2972.preheader ], [ %.2823.3, %B3106.loopexit.unr-lcssa ]
  %cre.2.2824.epil.init = phi double [ 0.000000e+00, %B2972.preheader ], [ %.2811.3, %B3106.loopexit.unr-lcssa ]
  %acc_v.2.2823.epil.init = phi double [ 0.000000e+00, %B2972.preheader ], [ %.2799.3, %B3106.loopexit.unr-lcssa ]
  %.2757819821.epil.init = phi i64 [ 0, %B2972.preheader ], [ %.2764.3, %B3106.loopexit.unr-lcssa ]
  %109 = shl i64 %.2757819821.epil.init, 3
  %scevgep498 = getelementptr i8, ptr %lsr.iv496, i64 %109
  %scevgep502 = getelementptr i8, ptr %lsr.iv500, i64 %109
  %scevgep504 = getelementptr i8, ptr %arg.w_r, i64 %109
  %scevgep507 = getelementptr i8, ptr %scevgep506, i64 %109
  br label %B2972.epil

B2972.epil:                                       ; preds = %B2972.epil, %B2972.epil.preheader
  %cim.2.2825.epil = phi double [ %.2823.epil, %B2972.epil ], [ %cim.2.2825.epil.init, %B2972.epil.preheader ]
  %cre.2.2824.epil = phi double [ %.2811.epil, %B2972.epil ], [ %cre.2.2824.epil.init, %B2972.epil.preheader ]
  %acc_v.2.2823.epil = phi double [ %.2799.epil, %B2972.epil ], [ %acc_v.2.2823.epil.init, %B2972.epil.preheader ]
  %epil.iter = phi i64 [ %epil.iter.next, %B2972.epil ], [ 0, %B2972.epil.preheader ]
  %110 = shl nuw nsw i64 %epil.iter, 3
  %scevgep508 = getelementptr i8, ptr %scevgep507, i64 %110
  %.2793.epil = load double, ptr %scevgep508, align 8
  %111 = shl nuw nsw i64 %epil.iter, 3
  %scevgep505 = getelementptr i8, ptr %scevgep504, i64 %111
  %.2796.epil = load double, ptr %scevgep505, align 8
  %.2797.epil = fmul double %.2793.epil, %.2796.epil
  %.2799.epil = fadd double %acc_v.2.2823.epil, %.2797.epil
  %112 = shl nuw nsw i64 %epil.iter, 3
  %scevgep503 = getelementptr i8, ptr %scevgep502, i64 %112
  %.2808.epil = load double, ptr %scevgep503, align 8
  %.2809.epil = fmul double %.2793.epil, %.2808.epil
  %.2811.epil = fadd double %cre.2.2824.epil, %.2809.epil
  %113 = shl nuw nsw i64 %epil.iter, 3
  %scevgep499 = getelementptr i8, ptr %scevgep498, i64 %113
  %.2820.epil = load double, ptr %scevgep499, align 8
  %.2821.epil = fmul double %.2793.epil, %.2820.epil
  %.2823.epil = fadd double %cim.2.2825.epil, %.2821.epil
  %epil.iter.next = add i64 %epil.iter, 1
  %epil.iter.cmp.not = icmp eq i64 %xtraiter203, %epil.iter.next
  br i1 %epil.iter.cmp.not, label %B3106, label %B2972.epil, !llvm.loop !7

B3106:                                            ; preds = %B2972.epil, %B3106.loopexit.unr-lcssa, %B2810.endif
  %acc_v.2.2.lcssa = phi double [ 0.000000e+00, %B2810.endif ], [ %.2799.3, %B3106.loopexit.unr-lcssa ], [ %.2799.epil, %B2972.epil ]
  %cre.2.2.lcssa = phi double [ 0.000000e+00, %B2810.endif ], [ %.2811.3, %B3106.loopexit.unr-lcssa ], [ %.2811.epil, %B2972.epil ]
  %cim.2.2.lcssa = phi double [ 0.000000e+00, %B2810.endif ], [ %.2823.3, %B3106.loopexit.unr-lcssa ], [ %.2823.epil, %B2972.epil ]
  %.2841.not = icmp slt i64 %.935835940, %.525
  br i1 %.2841.not, label %B3992, label %B3120

B3120:                                            ; preds = %B3106
  %.2849 = icmp eq i64 %.935835940, %.525
  br i1 %.2849, label %B3192, label %B3142

B3142:                                            ; preds = %B3120
  %.2869 = icmp eq i64 %kb.4.1947, %.2867
  br i1 %.2869, label %B3166, label %B3182

B3166:                                            ; preds = %B3142
  %.2874 = add nsw i64 %b.3.1946, 1
  br label %B3192

B3182:                                            ; preds = %B3142
  %.2889 = add nsw i64 %kb.4.1947, 1
  br label %B3192

B3192:                                            ; preds = %B3120, %B3182, %B3166
  %b.5.3 = phi i64 [ %b.3.1946, %B3182 ], [ %.2874, %B3166 ], [ %.539, %B3120 ]
  %kb.6.3 = phi i64 [ %.2889, %B3182 ], [ %.546, %B3166 ], [ %.546, %B3120 ]
  %.2896 = shl nsw i64 %kb.6.3, 1
  %.2898 = getelementptr double, ptr %arg.plain, i64 %.2896
  %.2899 = load double, ptr %.2898, align 8
  %.2905 = or disjoint i64 %.2896, 1
  %.2907 = getelementptr double, ptr %arg.plain, i64 %.2905
  %.2908 = load double, ptr %.2907, align 8
  %.2919.idx = mul i64 %b.5.3, 112
  %.2919 = getelementptr i8, ptr %arg.acc, i64 %.2919.idx
  %.2920 = load double, ptr %.2919, align 8
  %.2923 = fmul double %y.4.2, %.2899
  %.2924 = fadd double %.2923, %.2920
  store double %.2924, ptr %.2919, align 8
  %.2932 = getelementptr i8, ptr %.2919, i64 8
  %.2933 = load double, ptr %.2932, align 8
  %.2936 = fmul double %y.4.2, %.2908
  %.2939 = fadd double %.2936, %.2933
  store double %.2939, ptr %.2932, align 8
  %.2946 = getelementptr i8, ptr %.2919, i64 16
  %.2947 = load double, ptr %.2946, align 8
  %.2951 = getelementptr double, ptr %arg.trend, i64 %.2896
  %.2952 = load double, ptr %.2951, align 8
  %.2954 = fmul double %"$phi1720.2.2.2", %.2952
  %.2955 = fadd double %.2947, %.2954
  store double %.2955, ptr %.2946, align 8
  %.2962 = getelementptr i8, ptr %.2919, i64 24
  %.2963 = load double, ptr %.2962, align 8
  %.2968 = getelementptr double, ptr %arg.trend, i64 %.2905
  %.2969 = load double, ptr %.2968, align 8
  %.2971 = fmul double %"$phi1720.2.2.2", %.2969
  %.2974 = fadd double %.2963, %.2971
  store double %.2974, ptr %.2962, align 8
  %.2980 = fcmp ogt double %v.2.1944, %.196
  %"$phi3492.2.2.3" = select i1 %.2980, double %v.2.1944, double %.196
  %.3006 = fdiv double %"$phi3492.2.2.3", %.194
  %.3009 = tail call double @llvm.log.f64(double %.3006)
  %.3013 = getelementptr i8, ptr %.2919, i64 32
  %.3014 = load double, ptr %.3013, align 8
  %.3016 = fmul double %.3009, %.2899
  %.3017 = fadd double %.3016, %.3014
  store double %.3017, ptr %.3013, align 8
  %.3024 = getelementptr i8, ptr %.2919, i64 40
  %.3025 = load double, ptr %.3024, align 8
  %.3027 = fmul double %.3009, %.2908
  %.3028 = fadd double %.3027, %.3025
  store double %.3028, ptr %.3024, align 8
  %.3035 = getelementptr i8, ptr %.2919, i64 48
  %.3036 = load double, ptr %.3035, align 8
  %.3038 = fmul double %.3006, %.2899
  %.3039 = fadd double %.3038, %.3036
  store double %.3039, ptr %.3035, align 8
  %.3046 = getelementptr i8, ptr %.2919, i64 56
  %.3047 = load double, ptr %.3046, align 8
  %.3049 = fmul double %.3006, %.2908
  %.3050 = fadd double %.3049, %.3047
  store double %.3050, ptr %.3046, align 8
  %.3057 = getelementptr i8, ptr %.2919, i64 64
  %.3058 = load double, ptr %.3057, align 8
  %.3064 = fdiv double %nv.2.1945, %.194
  %.3066 = fmul double %.3064, %.2899
  %.3067 = fadd double %.3066, %.3058
  store double %.3067, ptr %.3057, align 8
  %.3074 = getelementptr i8, ptr %.2919, i64 72
  %.3075 = load double, ptr %.3074, align 8
  %.3083 = fmul double %.3064, %.2908
  %.3084 = fadd double %.3083, %.3075
  store double %.3084, ptr %.3074, align 8
  %.3091 = getelementptr i8, ptr %.2919, i64 80
  %.3092 = load double, ptr %.3091, align 8
  %.3095 = fmul double %cre.2.2.lcssa, %.2899
  %.3096 = fadd double %.3095, %.3092
  store double %.3096, ptr %.3091, align 8
  %.3103 = getelementptr i8, ptr %.2919, i64 88
  %.3104 = load double, ptr %.3103, align 8
  %.3107 = fmul double %cre.2.2.lcssa, %.2908
  %.3110 = fadd double %.3107, %.3104
  store double %.3110, ptr %.3103, align 8
  %.3117 = getelementptr i8, ptr %.2919, i64 96
  %.3118 = load double, ptr %.3117, align 8
  %.3121 = fmul double %cim.2.2.lcssa, %.2899
  %.3124 = fadd double %.3121, %.3118
  store double %.3124, ptr %.3117, align 8
  %.3133 = getelementptr i8, ptr %.2919, i64 104
  %.3134 = load double, ptr %.3133, align 8
  %.3137 = fmul double %cim.2.2.lcssa, %.2908
  %.3142 = fadd double %.3137, %.3134
  store double %.3142, ptr %.3133, align 8
  br label %B3992

B3992:                                            ; preds = %B3192, %B3106
  %b.4.2 = phi i64 [ %b.5.3, %B3192 ], [ %b.3.1946, %B3106 ]
  %kb.5.2 = phi i64 [ %kb.6.3, %B3192 ], [ %kb.4.1947, %B3106 ]
  %.3161 = fmul double %.118, %nv.2.1945
  %.3168 = getelementptr double, ptr %arg.noise, i64 %.2242
  %.3169 = load double, ptr %.3168, align 8
  %.3170 = fadd double %.3161, %.3169
  %.3176 = fmul double %.118, %v.2.1944
  %.3180 = fadd double %.3176, %acc_v.2.2.lcssa
  %.3191 = fadd double %.3180, %.3169
  %.3198 = fcmp ogt double %.3191, %.3196
  %"$phi4088.2.2.2" = select i1 %.3198, double %.3191, double %.3196
  %.3222 = fcmp olt double %"$phi4088.2.2.2", %.188
  %"$phi4108.2.2.2" = select i1 %.3222, double %"$phi4088.2.2.2", double %.188
  %exitcond1293.not = icmp eq i64 %.503, %.942
  br i1 %exitcond1293.not, label %B4114, label %B1002

B4114:                                            ; preds = %B3992, %B944.endif, %B2796
  %scevgep228 = getelementptr i8, ptr %lsr.iv, i64 %23
  %scevgep308 = getelementptr i8, ptr %lsr.iv307, i64 %23
  %scevgep263 = getelementptr i8, ptr %lsr.iv262, i64 %23
  %scevgep289 = getelementptr i8, ptr %lsr.iv288, i64 %23
  %scevgep299 = getelementptr i8, ptr %lsr.iv298, i64 %23
  %scevgep478 = getelementptr i8, ptr %lsr.iv477, i64 %57
  %scevgep488 = getelementptr i8, ptr %lsr.iv487, i64 %57
  %scevgep497 = getelementptr i8, ptr %lsr.iv496, i64 %57
  %scevgep501 = getelementptr i8, ptr %lsr.iv500, i64 %57
  %exitcond1294.not = icmp eq i64 %.438, %.63
  br i1 %exitcond1294.not, label %common.ret, label %B472.endif

common.ret:                                       ; preds = %B4114, %B0.else.if
  store ptr null, ptr %retptr, align 8
  ret i32 0

B4119.thread:                                     ; preds = %B2668
  %exitcond1290.not6 = icmp eq i64 %47, %.2342801803
  %114 = add i64 %.2342801803, 1
  br i1 %exitcond1290.not6, label %B2796, label %B2668.outer

B2668.outer:                                      ; preds = %B2668.outer.preheader, %B4119.thread
  %bad.2.2806.ph = phi i1 [ true, %B4119.thread ], [ false, %B2668.outer.preheader ]
  %log_peak.2.2805.ph = phi double [ %log_peak.2.2805, %B4119.thread ], [ 0xFFF0000000000000, %B2668.outer.preheader ]
  %.2342801803.ph = phi i64 [ %114, %B4119.thread ], [ 0, %B2668.outer.preheader ]
  br label %B2668

B472.endif:                                       ; preds = %B472.endif.lr.ph, %B4114
  %lsr.iv500 = phi ptr [ %arg.rows_re, %B472.endif.lr.ph ], [ %scevgep501, %B4114 ]
  %lsr.iv496 = phi ptr [ %arg.rows_im, %B472.endif.lr.ph ], [ %scevgep497, %B4114 ]
  %lsr.iv487 = phi ptr [ %scevgep486, %B472.endif.lr.ph ], [ %scevgep488, %B4114 ]
  %lsr.iv477 = phi ptr [ %scevgep476, %B472.endif.lr.ph ], [ %scevgep478, %B4114 ]
  %lsr.iv307 = phi ptr [ %arg.f0, %B472.endif.lr.ph ], [ %scevgep308, %B4114 ]
  %lsr.iv298 = phi ptr [ %invariant.gep, %B472.endif.lr.ph ], [ %scevgep299, %B4114 ]
  %lsr.iv288 = phi ptr [ %scevgep287, %B472.endif.lr.ph ], [ %scevgep289, %B4114 ]
  %lsr.iv262 = phi ptr [ %scevgep261, %B472.endif.lr.ph ], [ %scevgep263, %B4114 ]
  %lsr.iv = phi ptr [ %scevgep227, %B472.endif.lr.ph ], [ %scevgep228, %B4114 ]
  %.4319721094 = phi i64 [ 0, %B472.endif.lr.ph ], [ %.438, %B4114 ]
  %115 = icmp sgt i64 %.55, 0
  %116 = mul i64 %14, %.4319721094
  %117 = add i64 %13, %116
  %.438 = add nuw nsw i64 %.4319721094, 1
  %.469.idx = mul i64 %.4319721094, 24
  %.469 = getelementptr i8, ptr %arg.job_f, i64 %.469.idx
  %.470 = load double, ptr %.469, align 8
  %.478 = getelementptr i8, ptr %.469, i64 8
  %.479 = load double, ptr %.478, align 8
  %.487 = getelementptr i8, ptr %.469, i64 16
  %.488 = load double, ptr %.487, align 8
  %.495.idx = shl i64 %.4319721094, 6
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
  br i1 %115, label %iter.check153, label %B856.endif

iter.check153:                                    ; preds = %B472.endif
  %118 = icmp ult i64 %.55, 4
  %119 = mul i64 %18, %.4319721094
  %120 = add i64 %17, %119
  %diff.check149 = icmp ult i64 %120, 128
  %or.cond182 = select i1 %118, i1 true, i1 %diff.check149
  br i1 %or.cond182, label %B812.preheader, label %vector.main.loop.iter.check155

vector.main.loop.iter.check155:                   ; preds = %iter.check153
  %121 = icmp ult i64 %.55, 16
  br i1 %121, label %vec.epilog.ph172, label %vector.body159.preheader

vector.body159.preheader:                         ; preds = %vector.main.loop.iter.check155
  br label %vector.body159

vector.body159:                                   ; preds = %vector.body159.preheader, %vector.body159
  %index160 = phi i64 [ %index.next165, %vector.body159 ], [ 0, %vector.body159.preheader ]
  %122 = shl i64 %index160, 3
  %scevgep234 = getelementptr i8, ptr %lsr.iv, i64 %122
  %scevgep235 = getelementptr i8, ptr %scevgep234, i64 -96
  %123 = shl i64 %index160, 3
  %scevgep232 = getelementptr i8, ptr %lsr.iv, i64 %123
  %scevgep233 = getelementptr i8, ptr %scevgep232, i64 -64
  %124 = shl i64 %index160, 3
  %scevgep230 = getelementptr i8, ptr %lsr.iv, i64 %124
  %scevgep231 = getelementptr i8, ptr %scevgep230, i64 -32
  %125 = shl i64 %index160, 3
  %scevgep229 = getelementptr i8, ptr %lsr.iv, i64 %125
  %wide.load161 = load <4 x double>, ptr %scevgep235, align 8
  %wide.load162 = load <4 x double>, ptr %scevgep233, align 8
  %wide.load163 = load <4 x double>, ptr %scevgep231, align 8
  %wide.load164 = load <4 x double>, ptr %scevgep229, align 8
  %sunkaddr581 = mul i64 %index160, 8
  %sunkaddr582 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr581
  store <4 x double> %wide.load161, ptr %sunkaddr582, align 8
  %sunkaddr583 = mul i64 %index160, 8
  %sunkaddr584 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr583
  %sunkaddr585 = getelementptr i8, ptr %sunkaddr584, i64 32
  store <4 x double> %wide.load162, ptr %sunkaddr585, align 8
  %sunkaddr586 = mul i64 %index160, 8
  %sunkaddr587 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr586
  %sunkaddr588 = getelementptr i8, ptr %sunkaddr587, i64 64
  store <4 x double> %wide.load163, ptr %sunkaddr588, align 8
  %sunkaddr589 = mul i64 %index160, 8
  %sunkaddr590 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr589
  %sunkaddr591 = getelementptr i8, ptr %sunkaddr590, i64 96
  store <4 x double> %wide.load164, ptr %sunkaddr591, align 8
  %index.next165 = add nuw i64 %index160, 16
  %126 = icmp eq i64 %n.vec158, %index.next165
  br i1 %126, label %middle.block166, label %vector.body159, !llvm.loop !9

middle.block166:                                  ; preds = %vector.body159
  %127 = icmp eq i64 %.55, %n.vec158
  br i1 %127, label %B856.endif, label %vec.epilog.iter.check170

vec.epilog.iter.check170:                         ; preds = %middle.block166
  %128 = and i64 %.55, 12
  %129 = icmp eq i64 %128, 0
  br i1 %129, label %B812.preheader, label %vec.epilog.ph172, !prof !10

vec.epilog.ph172:                                 ; preds = %vector.main.loop.iter.check155, %vec.epilog.iter.check170
  %vec.epilog.resume.val168 = phi i64 [ %n.vec158, %vec.epilog.iter.check170 ], [ 0, %vector.main.loop.iter.check155 ]
  br label %vec.epilog.vector.body175

vec.epilog.vector.body175:                        ; preds = %vec.epilog.vector.body175, %vec.epilog.ph172
  %index176 = phi i64 [ %vec.epilog.resume.val168, %vec.epilog.ph172 ], [ %index.next178, %vec.epilog.vector.body175 ]
  %130 = shl i64 %index176, 3
  %scevgep239 = getelementptr i8, ptr %lsr.iv307, i64 %130
  %wide.load177 = load <4 x double>, ptr %scevgep239, align 8
  %131 = shl i64 %index176, 3
  %scevgep236 = getelementptr i8, ptr %arg.scratch, i64 %131
  store <4 x double> %wide.load177, ptr %scevgep236, align 8
  %index.next178 = add nuw i64 %index176, 4
  %132 = icmp eq i64 %n.vec174, %index.next178
  br i1 %132, label %vec.epilog.middle.block179, label %vec.epilog.vector.body175, !llvm.loop !11

vec.epilog.middle.block179:                       ; preds = %vec.epilog.vector.body175
  %133 = icmp eq i64 %.55, %n.vec174
  br i1 %133, label %B856.endif, label %B812.preheader

B812.preheader:                                   ; preds = %iter.check153, %vec.epilog.iter.check170, %vec.epilog.middle.block179
  %.636730732.ph = phi i64 [ 0, %iter.check153 ], [ %n.vec158, %vec.epilog.iter.check170 ], [ %n.vec174, %vec.epilog.middle.block179 ]
  %134 = sub nsw i64 %.55, %.636730732.ph
  %xtraiter = and i64 %134, 7
  %lcmp.mod.not = icmp eq i64 %xtraiter, 0
  br i1 %lcmp.mod.not, label %B812.prol.loopexit, label %B812.prol.preheader

B812.prol.preheader:                              ; preds = %B812.preheader
  br label %B812.prol

B812.prol:                                        ; preds = %B812.prol.preheader, %B812.prol
  %lsr.iv244 = phi i64 [ %xtraiter, %B812.prol.preheader ], [ %lsr.iv.next, %B812.prol ]
  %.636730732.prol = phi i64 [ %.643.prol, %B812.prol ], [ %.636730732.ph, %B812.prol.preheader ]
  %.643.prol = add nuw i64 %.636730732.prol, 1
  %135 = shl i64 %.636730732.prol, 3
  %scevgep243 = getelementptr i8, ptr %lsr.iv307, i64 %135
  %.674.prol = load double, ptr %scevgep243, align 8
  %136 = shl i64 %.636730732.prol, 3
  %scevgep240 = getelementptr i8, ptr %arg.scratch, i64 %136
  store double %.674.prol, ptr %scevgep240, align 8
  %lsr.iv.next = add nsw i64 %lsr.iv244, -1
  %prol.iter.cmp.not = icmp eq i64 %lsr.iv.next, 0
  br i1 %prol.iter.cmp.not, label %B812.prol.loopexit, label %B812.prol, !llvm.loop !12

B812.prol.loopexit:                               ; preds = %B812.prol, %B812.preheader
  %.636730732.unr = phi i64 [ %.636730732.ph, %B812.preheader ], [ %.643.prol, %B812.prol ]
  %137 = sub nsw i64 %.636730732.ph, %.55
  %138 = icmp ugt i64 %137, -8
  br i1 %138, label %B856.endif, label %B812.preheader219

B812.preheader219:                                ; preds = %B812.prol.loopexit
  br label %B812

B856.endif:                                       ; preds = %B812, %B812.prol.loopexit, %middle.block166, %vec.epilog.middle.block179, %B472.endif
  %139 = icmp sgt i64 %.57, -2
  br i1 %139, label %iter.check115, label %B944.endif

iter.check115:                                    ; preds = %B856.endif
  %140 = icmp ult i64 %16, 4
  %diff.check111 = icmp ult i64 %117, 128
  %or.cond183 = select i1 %140, i1 true, i1 %diff.check111
  br i1 %or.cond183, label %B894.preheader, label %vector.main.loop.iter.check117

vector.main.loop.iter.check117:                   ; preds = %iter.check115
  %141 = icmp ult i64 %16, 16
  br i1 %141, label %vec.epilog.ph134, label %vector.body121.preheader

vector.body121.preheader:                         ; preds = %vector.main.loop.iter.check117
  br label %vector.body121

vector.body121:                                   ; preds = %vector.body121.preheader, %vector.body121
  %index122 = phi i64 [ %index.next127, %vector.body121 ], [ 0, %vector.body121.preheader ]
  %142 = shl i64 %index122, 3
  %scevgep295 = getelementptr i8, ptr %lsr.iv288, i64 %142
  %scevgep296 = getelementptr i8, ptr %scevgep295, i64 -96
  %143 = shl i64 %index122, 3
  %scevgep293 = getelementptr i8, ptr %lsr.iv288, i64 %143
  %scevgep294 = getelementptr i8, ptr %scevgep293, i64 -64
  %144 = shl i64 %index122, 3
  %scevgep291 = getelementptr i8, ptr %lsr.iv288, i64 %144
  %scevgep292 = getelementptr i8, ptr %scevgep291, i64 -32
  %145 = shl i64 %index122, 3
  %scevgep290 = getelementptr i8, ptr %lsr.iv288, i64 %145
  %wide.load123 = load <4 x double>, ptr %scevgep296, align 8
  %wide.load124 = load <4 x double>, ptr %scevgep294, align 8
  %wide.load125 = load <4 x double>, ptr %scevgep292, align 8
  %wide.load126 = load <4 x double>, ptr %scevgep290, align 8
  %146 = shl i64 %index122, 3
  %scevgep285 = getelementptr i8, ptr %scevgep279, i64 %146
  %scevgep286 = getelementptr i8, ptr %scevgep285, i64 -96
  %147 = shl i64 %index122, 3
  %scevgep283 = getelementptr i8, ptr %scevgep279, i64 %147
  %scevgep284 = getelementptr i8, ptr %scevgep283, i64 -64
  %148 = shl i64 %index122, 3
  %scevgep281 = getelementptr i8, ptr %scevgep279, i64 %148
  %scevgep282 = getelementptr i8, ptr %scevgep281, i64 -32
  %149 = shl i64 %index122, 3
  %scevgep280 = getelementptr i8, ptr %scevgep279, i64 %149
  store <4 x double> %wide.load123, ptr %scevgep286, align 8
  store <4 x double> %wide.load124, ptr %scevgep284, align 8
  store <4 x double> %wide.load125, ptr %scevgep282, align 8
  store <4 x double> %wide.load126, ptr %scevgep280, align 8
  %index.next127 = add nuw i64 %index122, 16
  %150 = icmp eq i64 %n.vec120, %index.next127
  br i1 %150, label %middle.block128, label %vector.body121, !llvm.loop !13

middle.block128:                                  ; preds = %vector.body121
  %151 = icmp eq i64 %16, %n.vec120
  br i1 %151, label %B944.endif, label %vec.epilog.iter.check132

vec.epilog.iter.check132:                         ; preds = %middle.block128
  %152 = and i64 %16, 12
  %153 = icmp eq i64 %152, 0
  br i1 %153, label %B894.preheader, label %vec.epilog.ph134, !prof !10

vec.epilog.ph134:                                 ; preds = %vector.main.loop.iter.check117, %vec.epilog.iter.check132
  %vec.epilog.resume.val130 = phi i64 [ %n.vec120, %vec.epilog.iter.check132 ], [ 0, %vector.main.loop.iter.check117 ]
  br label %vec.epilog.vector.body137

vec.epilog.vector.body137:                        ; preds = %vec.epilog.vector.body137, %vec.epilog.ph134
  %index138 = phi i64 [ %vec.epilog.resume.val130, %vec.epilog.ph134 ], [ %index.next140, %vec.epilog.vector.body137 ]
  %154 = shl i64 %index138, 3
  %scevgep300 = getelementptr i8, ptr %lsr.iv298, i64 %154
  %wide.load139 = load <4 x double>, ptr %scevgep300, align 8
  %155 = shl i64 %index138, 3
  %scevgep297 = getelementptr i8, ptr %1, i64 %155
  store <4 x double> %wide.load139, ptr %scevgep297, align 8
  %index.next140 = add nuw i64 %index138, 4
  %156 = icmp eq i64 %n.vec136, %index.next140
  br i1 %156, label %vec.epilog.middle.block141, label %vec.epilog.vector.body137, !llvm.loop !14

vec.epilog.middle.block141:                       ; preds = %vec.epilog.vector.body137
  %157 = icmp eq i64 %16, %n.vec136
  br i1 %157, label %B944.endif, label %B894.preheader

B894.preheader:                                   ; preds = %iter.check115, %vec.epilog.iter.check132, %vec.epilog.middle.block141
  %.765735739.ph = phi i64 [ %storemerge706, %iter.check115 ], [ %ind.end145, %vec.epilog.iter.check132 ], [ %19, %vec.epilog.middle.block141 ]
  %.772736738.ph = phi i64 [ 0, %iter.check115 ], [ %n.vec120, %vec.epilog.iter.check132 ], [ %n.vec136, %vec.epilog.middle.block141 ]
  %158 = add i64 %.765735739.ph, 1
  %159 = shl i64 %.772736738.ph, 3
  %160 = add i64 %24, %159
  br label %B894

B944.endif:                                       ; preds = %B894, %middle.block128, %vec.epilog.middle.block141, %B856.endif
  %.929923.not = icmp slt i64 %.503, 1
  br i1 %.929923.not, label %B4114, label %B1002.lr.ph

B1002.lr.ph:                                      ; preds = %B944.endif
  %.1183 = uitofp nneg i64 %.518 to double
  %.2866 = add i64 %.532, -1
  %.2867 = add i64 %.2866, %.546
  br label %B1002

B1016.endif.endif:                                ; preds = %B1002
  %.995 = add nuw nsw i64 %sig_end.2.1949, 64
  %.13.i = tail call i64 @llvm.smin.i64(i64 %.995, i64 %.503)
  %.1066 = sub i64 %.13.i, %sig_end.2.1949
  %.1115744.not = icmp slt i64 %.1066, 1
  br i1 %.1115744.not, label %B1294, label %B1102.lr.ph

B1102.lr.ph:                                      ; preds = %B1016.endif.endif
  %.neg = add i64 %sig_end.2.1949, 1
  %xtraiter194 = and i64 %.1066, 1
  %lcmp.mod195.not = icmp eq i64 %xtraiter194, 0
  br i1 %lcmp.mod195.not, label %B1102.prol.loopexit, label %B1102.prol

B1102.prol:                                       ; preds = %B1102.lr.ph
  %161 = icmp sgt i64 %.518, 1
  %.1124.prol = add nsw i64 %.1066, -1
  %.1128.prol = add nuw i64 %sig_end.2.1949, 1
  %.1177.prol = icmp slt i64 %sig_end.2.1949, %.518
  %or.cond.prol = and i1 %161, %.1177.prol
  %.1180.prol = sitofp i64 %sig_end.2.1949 to double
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
  %sunkaddr592 = mul i64 %.339, 8
  %sunkaddr593 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr592
  store double %.1206.prol, ptr %sunkaddr593, align 8
  br label %B1102.prol.loopexit

B1102.prol.loopexit:                              ; preds = %B1216.prol, %B1102.lr.ph
  %.1114742746.unr = phi i64 [ %.1066, %B1102.lr.ph ], [ %.1124.prol, %B1216.prol ]
  %.1121743745.unr = phi i64 [ %sig_end.2.1949, %B1102.lr.ph ], [ %.1128.prol, %B1216.prol ]
  %162 = icmp eq i64 %.503, %.neg
  br i1 %162, label %B1294, label %B1102.preheader

B1102.preheader:                                  ; preds = %B1102.prol.loopexit
  %163 = add i64 %.1114742746.unr, 2
  %164 = shl i64 %.1121743745.unr, 3
  %165 = shl i64 %sig_end.2.1949, 3
  %166 = sub i64 %164, %165
  %scevgep313 = getelementptr i8, ptr %scevgep312, i64 %166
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

B1874.endif:                                      ; preds = %B1874.endif.preheader, %B2254
  %lsr.iv318 = phi ptr [ %scevgep317, %B1874.endif.preheader ], [ %scevgep319, %B2254 ]
  %.1616773781 = phi i64 [ %.1626, %B2254 ], [ %storemerge710, %B1874.endif.preheader ]
  %.1623774780 = phi i64 [ %.1630, %B2254 ], [ 0, %B1874.endif.preheader ]
  %167 = icmp sgt i64 %..320, 0
  %.1626 = add nsw i64 %.1616773781, -1
  %.1630 = add nuw nsw i64 %.1623774780, 8
  br i1 %167, label %B1946.preheader, label %B2254

B1946.preheader:                                  ; preds = %B1874.endif
  br label %B1946

B2428.endif:                                      ; preds = %B2254, %B1628
  %168 = icmp ult i64 %2, %const_mat510
  br i1 %168, label %iter.check68, label %B2514.endif

iter.check68:                                     ; preds = %B2428.endif
  %169 = icmp ult i64 %storemerge711, 4
  br i1 %169, label %B2470.preheader, label %vector.main.loop.iter.check70

vector.main.loop.iter.check70:                    ; preds = %iter.check68
  %170 = icmp ult i64 %storemerge711, 16
  br i1 %170, label %vec.epilog.ph94, label %vector.body74.preheader

vector.body74.preheader:                          ; preds = %vector.main.loop.iter.check70
  br label %vector.body74

vector.body74:                                    ; preds = %vector.body74.preheader, %vector.body74
  %lsr.iv330 = phi i64 [ 0, %vector.body74.preheader ], [ %lsr.iv.next331, %vector.body74 ]
  %171 = shl i64 %lsr.iv330, 3
  %scevgep346 = getelementptr i8, ptr %scevgep332, i64 %171
  %scevgep347 = getelementptr i8, ptr %scevgep346, i64 -8
  %172 = shl i64 %lsr.iv330, 3
  %scevgep344 = getelementptr i8, ptr %scevgep332, i64 %172
  %scevgep345 = getelementptr i8, ptr %scevgep344, i64 -40
  %173 = shl i64 %lsr.iv330, 3
  %scevgep342 = getelementptr i8, ptr %scevgep332, i64 %173
  %scevgep343 = getelementptr i8, ptr %scevgep342, i64 -72
  %174 = shl i64 %lsr.iv330, 3
  %scevgep340 = getelementptr i8, ptr %scevgep332, i64 %174
  %scevgep341 = getelementptr i8, ptr %scevgep340, i64 -104
  %wide.load76 = load <4 x double>, ptr %scevgep347, align 8
  %wide.load77 = load <4 x double>, ptr %scevgep345, align 8
  %wide.load78 = load <4 x double>, ptr %scevgep343, align 8
  %wide.load79 = load <4 x double>, ptr %scevgep341, align 8
  %175 = shl i64 %lsr.iv330, 3
  %scevgep339 = getelementptr i8, ptr %scevgep332, i64 %175
  %176 = shl i64 %lsr.iv330, 3
  %scevgep337 = getelementptr i8, ptr %scevgep332, i64 %176
  %scevgep338 = getelementptr i8, ptr %scevgep337, i64 -32
  %177 = shl i64 %lsr.iv330, 3
  %scevgep335 = getelementptr i8, ptr %scevgep332, i64 %177
  %scevgep336 = getelementptr i8, ptr %scevgep335, i64 -64
  %178 = shl i64 %lsr.iv330, 3
  %scevgep333 = getelementptr i8, ptr %scevgep332, i64 %178
  %scevgep334 = getelementptr i8, ptr %scevgep333, i64 -96
  store <4 x double> %wide.load76, ptr %scevgep339, align 8
  store <4 x double> %wide.load77, ptr %scevgep338, align 8
  store <4 x double> %wide.load78, ptr %scevgep336, align 8
  store <4 x double> %wide.load79, ptr %scevgep334, align 8
  %lsr.iv.next331 = add i64 %lsr.iv330, -16
  %179 = icmp eq i64 %35, %lsr.iv.next331
  br i1 %179, label %middle.block88, label %vector.body74, !llvm.loop !15

middle.block88:                                   ; preds = %vector.body74
  %180 = icmp eq i64 %storemerge711, %n.vec73
  br i1 %180, label %B2514.endif, label %vec.epilog.iter.check92

vec.epilog.iter.check92:                          ; preds = %middle.block88
  %181 = and i64 %storemerge711, 12
  %182 = icmp eq i64 %181, 0
  br i1 %182, label %B2470.preheader, label %vec.epilog.ph94, !prof !10

vec.epilog.ph94:                                  ; preds = %vector.main.loop.iter.check70, %vec.epilog.iter.check92
  %vec.epilog.resume.val90 = phi i64 [ %n.vec73, %vec.epilog.iter.check92 ], [ 0, %vector.main.loop.iter.check70 ]
  %183 = mul i64 %vec.epilog.resume.val90, -1
  br label %vec.epilog.vector.body97

vec.epilog.vector.body97:                         ; preds = %vec.epilog.vector.body97, %vec.epilog.ph94
  %lsr.iv348 = phi i64 [ %lsr.iv.next349, %vec.epilog.vector.body97 ], [ %183, %vec.epilog.ph94 ]
  %184 = shl i64 %lsr.iv348, 3
  %scevgep352 = getelementptr i8, ptr %scevgep350, i64 %184
  %scevgep353 = getelementptr i8, ptr %scevgep352, i64 -8
  %wide.load99 = load <4 x double>, ptr %scevgep353, align 8
  %185 = shl i64 %lsr.iv348, 3
  %scevgep351 = getelementptr i8, ptr %scevgep350, i64 %185
  store <4 x double> %wide.load99, ptr %scevgep351, align 8
  %lsr.iv.next349 = add i64 %lsr.iv348, -4
  %186 = icmp eq i64 %39, %lsr.iv.next349
  br i1 %186, label %vec.epilog.middle.block103, label %vec.epilog.vector.body97, !llvm.loop !16

vec.epilog.middle.block103:                       ; preds = %vec.epilog.vector.body97
  %187 = icmp eq i64 %storemerge711, %n.vec96
  br i1 %187, label %B2514.endif, label %B2470.preheader

B2470.preheader:                                  ; preds = %iter.check68, %vec.epilog.iter.check92, %vec.epilog.middle.block103
  %.2052786790.ph = phi i64 [ %storemerge711, %iter.check68 ], [ %ind.end, %vec.epilog.iter.check92 ], [ %20, %vec.epilog.middle.block103 ]
  %.2059787789.ph = phi i64 [ %.1973, %iter.check68 ], [ %ind.end107, %vec.epilog.iter.check92 ], [ %21, %vec.epilog.middle.block103 ]
  %188 = add nuw nsw i64 %.2052786790.ph, 1
  %189 = shl i64 %.2059787789.ph, 3
  %scevgep357 = getelementptr i8, ptr %scevgep356, i64 %189
  br label %B2470

B2514.endif:                                      ; preds = %B2470, %middle.block88, %vec.epilog.middle.block103, %B2428.endif
  %190 = icmp slt i64 %.55, 1
  br i1 %190, label %B2584.endif, label %iter.check

iter.check:                                       ; preds = %B2514.endif
  br i1 %or.cond184, label %B2546.preheader, label %vector.main.loop.iter.check

vector.main.loop.iter.check:                      ; preds = %iter.check
  %191 = icmp ult i64 %.55, 16
  br i1 %191, label %vec.epilog.ph, label %vector.body49.preheader

vector.body49.preheader:                          ; preds = %vector.main.loop.iter.check
  br label %vector.body49

vector.body49:                                    ; preds = %vector.body49.preheader, %vector.body49
  %index50 = phi i64 [ %index.next55, %vector.body49 ], [ 0, %vector.body49.preheader ]
  %192 = shl i64 %index50, 3
  %scevgep375 = getelementptr i8, ptr %scevgep369, i64 %192
  %scevgep376 = getelementptr i8, ptr %scevgep375, i64 -96
  %193 = shl i64 %index50, 3
  %scevgep373 = getelementptr i8, ptr %scevgep369, i64 %193
  %scevgep374 = getelementptr i8, ptr %scevgep373, i64 -64
  %194 = shl i64 %index50, 3
  %scevgep371 = getelementptr i8, ptr %scevgep369, i64 %194
  %scevgep372 = getelementptr i8, ptr %scevgep371, i64 -32
  %195 = shl i64 %index50, 3
  %scevgep370 = getelementptr i8, ptr %scevgep369, i64 %195
  %wide.load51 = load <4 x double>, ptr %scevgep376, align 8
  %wide.load52 = load <4 x double>, ptr %scevgep374, align 8
  %wide.load53 = load <4 x double>, ptr %scevgep372, align 8
  %wide.load54 = load <4 x double>, ptr %scevgep370, align 8
  %sunkaddr594 = mul i64 %index50, 8
  %sunkaddr595 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr594
  store <4 x double> %wide.load51, ptr %sunkaddr595, align 8
  %sunkaddr596 = mul i64 %index50, 8
  %sunkaddr597 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr596
  %sunkaddr598 = getelementptr i8, ptr %sunkaddr597, i64 32
  store <4 x double> %wide.load52, ptr %sunkaddr598, align 8
  %sunkaddr599 = mul i64 %index50, 8
  %sunkaddr600 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr599
  %sunkaddr601 = getelementptr i8, ptr %sunkaddr600, i64 64
  store <4 x double> %wide.load53, ptr %sunkaddr601, align 8
  %sunkaddr602 = mul i64 %index50, 8
  %sunkaddr603 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr602
  %sunkaddr604 = getelementptr i8, ptr %sunkaddr603, i64 96
  store <4 x double> %wide.load54, ptr %sunkaddr604, align 8
  %index.next55 = add nuw i64 %index50, 16
  %196 = icmp eq i64 %n.vec158, %index.next55
  br i1 %196, label %middle.block56, label %vector.body49, !llvm.loop !17

middle.block56:                                   ; preds = %vector.body49
  %197 = icmp eq i64 %.55, %n.vec48
  br i1 %197, label %B2584.endif, label %vec.epilog.iter.check

vec.epilog.iter.check:                            ; preds = %middle.block56
  %198 = and i64 %.55, 12
  %199 = icmp eq i64 %198, 0
  br i1 %199, label %B2546.preheader, label %vec.epilog.ph, !prof !10

vec.epilog.ph:                                    ; preds = %vector.main.loop.iter.check, %vec.epilog.iter.check
  %vec.epilog.resume.val = phi i64 [ %n.vec48, %vec.epilog.iter.check ], [ 0, %vector.main.loop.iter.check ]
  %200 = add i64 %45, %vec.epilog.resume.val
  %201 = shl i64 %vec.epilog.resume.val, 3
  %scevgep379 = getelementptr i8, ptr %arg.scratch, i64 %201
  br label %vec.epilog.vector.body

vec.epilog.vector.body:                           ; preds = %vec.epilog.vector.body, %vec.epilog.ph
  %lsr.iv380 = phi ptr [ %scevgep381, %vec.epilog.vector.body ], [ %scevgep379, %vec.epilog.ph ]
  %lsr.iv377 = phi i64 [ %lsr.iv.next378, %vec.epilog.vector.body ], [ %200, %vec.epilog.ph ]
  %sunkaddr605 = getelementptr i8, ptr %lsr.iv380, i64 %28
  %sunkaddr606 = getelementptr i8, ptr %sunkaddr605, i64 32
  %wide.load61 = load <4 x double>, ptr %sunkaddr606, align 8
  store <4 x double> %wide.load61, ptr %lsr.iv380, align 8
  %lsr.iv.next378 = add i64 %lsr.iv377, 4
  %scevgep381 = getelementptr i8, ptr %lsr.iv380, i64 32
  %202 = icmp eq i64 %lsr.iv.next378, 0
  br i1 %202, label %vec.epilog.middle.block, label %vec.epilog.vector.body, !llvm.loop !18

vec.epilog.middle.block:                          ; preds = %vec.epilog.vector.body
  %203 = icmp eq i64 %.55, %n.vec59
  br i1 %203, label %B2584.endif, label %B2546.preheader

B2546.preheader:                                  ; preds = %iter.check, %vec.epilog.iter.check, %vec.epilog.middle.block
  %.2193794796.ph = phi i64 [ 0, %iter.check ], [ %n.vec48, %vec.epilog.iter.check ], [ %n.vec59, %vec.epilog.middle.block ]
  %204 = sub nsw i64 %.55, %.2193794796.ph
  %xtraiter197 = and i64 %204, 7
  %lcmp.mod198.not = icmp eq i64 %xtraiter197, 0
  br i1 %lcmp.mod198.not, label %B2546.prol.loopexit, label %B2546.prol.preheader

B2546.prol.preheader:                             ; preds = %B2546.preheader
  %205 = shl i64 %.2193794796.ph, 3
  %scevgep383 = getelementptr i8, ptr %arg.scratch, i64 %205
  %206 = mul nsw i64 %xtraiter197, -1
  br label %B2546.prol

B2546.prol:                                       ; preds = %B2546.prol.preheader, %B2546.prol
  %lsr.iv387 = phi i64 [ 0, %B2546.prol.preheader ], [ %lsr.iv.next388, %B2546.prol ]
  %lsr.iv384 = phi ptr [ %scevgep383, %B2546.prol.preheader ], [ %scevgep385, %B2546.prol ]
  %sunkaddr607 = getelementptr i8, ptr %lsr.iv384, i64 %28
  %sunkaddr608 = getelementptr i8, ptr %sunkaddr607, i64 32
  %.2229.prol = load double, ptr %sunkaddr608, align 8
  store double %.2229.prol, ptr %lsr.iv384, align 8
  %scevgep385 = getelementptr i8, ptr %lsr.iv384, i64 8
  %lsr.iv.next388 = add nsw i64 %lsr.iv387, -1
  %prol.iter199.cmp.not = icmp eq i64 %206, %lsr.iv.next388
  br i1 %prol.iter199.cmp.not, label %B2546.prol.loopexit.loopexit, label %B2546.prol, !llvm.loop !19

B2546.prol.loopexit.loopexit:                     ; preds = %B2546.prol
  %207 = sub i64 %.2193794796.ph, %lsr.iv.next388
  br label %B2546.prol.loopexit

B2546.prol.loopexit:                              ; preds = %B2546.prol.loopexit.loopexit, %B2546.preheader
  %.2193794796.unr = phi i64 [ %.2193794796.ph, %B2546.preheader ], [ %207, %B2546.prol.loopexit.loopexit ]
  %208 = sub nsw i64 %.2193794796.ph, %.55
  %209 = icmp ugt i64 %208, -8
  br i1 %209, label %B2584.endif, label %B2546.preheader217

B2546.preheader217:                               ; preds = %B2546.prol.loopexit
  br label %B2546

B2584.endif:                                      ; preds = %B2546, %B2546.prol.loopexit, %middle.block56, %vec.epilog.middle.block, %B2514.endif
  %210 = icmp slt i64 %.59, 1
  %.2242 = add nsw i64 %.935835940, %.496
  %.2244 = getelementptr double, ptr %arg.dist, i64 %.2242
  %.2245 = load double, ptr %.2244, align 8
  br i1 %210, label %B2744, label %B2668.outer.preheader

B2668.outer.preheader:                            ; preds = %B2584.endif
  br label %B2668.outer

B2810.endif:                                      ; preds = %B2744
  %211 = icmp sgt i64 %.61, 0
  br i1 %211, label %B2842.preheader, label %B3106

B2842.preheader:                                  ; preds = %B2810.endif
  br i1 %or.cond185, label %B2842.preheader186, label %vector.ph

vector.ph:                                        ; preds = %B2842.preheader
  %broadcast.splatinsert = insertelement <4 x double> poison, double %.2245, i64 0
  %broadcast.splat = shufflevector <4 x double> %broadcast.splatinsert, <4 x double> poison, <4 x i32> zeroinitializer
  br label %vector.body

vector.body:                                      ; preds = %vector.body, %vector.ph
  %index = phi i64 [ 0, %vector.ph ], [ %index.next, %vector.body ]
  %212 = shl i64 %index, 3
  %scevgep423 = getelementptr i8, ptr %4, i64 %212
  %wide.load = load <4 x double>, ptr %scevgep423, align 8
  %213 = fadd <4 x double> %broadcast.splat, %wide.load
  %214 = tail call <4 x double> @llvm.exp.v4f64(<4 x double> %213)
  %215 = shl i64 %index, 3
  %scevgep422 = getelementptr i8, ptr %5, i64 %215
  store <4 x double> %214, ptr %scevgep422, align 8
  %index.next = add nuw i64 %index, 4
  %216 = icmp eq i64 %n.vec, %index.next
  br i1 %216, label %middle.block, label %vector.body, !llvm.loop !20

middle.block:                                     ; preds = %vector.body
  %217 = icmp eq i64 %.61, %n.vec
  br i1 %217, label %B2972.preheader, label %B2842.preheader186

B2842.preheader186:                               ; preds = %B2842.preheader, %middle.block
  %.2608812814.ph = phi i64 [ 0, %B2842.preheader ], [ %n.vec, %middle.block ]
  %218 = sub nsw i64 %.61, %.2608812814.ph
  %xtraiter200 = and i64 %218, 7
  %lcmp.mod201.not = icmp eq i64 %xtraiter200, 0
  br i1 %lcmp.mod201.not, label %B2842.prol.loopexit, label %B2842.prol.preheader

B2842.prol.preheader:                             ; preds = %B2842.preheader186
  br label %B2842.prol

B2842.prol:                                       ; preds = %B2842.prol.preheader, %B2842.prol
  %lsr.iv426 = phi i64 [ %xtraiter200, %B2842.prol.preheader ], [ %lsr.iv.next427, %B2842.prol ]
  %.2608812814.prol = phi i64 [ %.2615.prol, %B2842.prol ], [ %.2608812814.ph, %B2842.prol.preheader ]
  %.2615.prol = add nuw i64 %.2608812814.prol, 1
  %219 = shl i64 %.2608812814.prol, 3
  %scevgep425 = getelementptr i8, ptr %4, i64 %219
  %.2646.prol = load double, ptr %scevgep425, align 8
  %.2648.prol = fadd double %.2245, %.2646.prol
  %.2649.prol = tail call double @llvm.exp.f64(double %.2648.prol)
  %220 = shl i64 %.2608812814.prol, 3
  %scevgep424 = getelementptr i8, ptr %5, i64 %220
  store double %.2649.prol, ptr %scevgep424, align 8
  %lsr.iv.next427 = add nsw i64 %lsr.iv426, -1
  %prol.iter202.cmp.not = icmp eq i64 %lsr.iv.next427, 0
  br i1 %prol.iter202.cmp.not, label %B2842.prol.loopexit, label %B2842.prol, !llvm.loop !21

B2842.prol.loopexit:                              ; preds = %B2842.prol, %B2842.preheader186
  %.2608812814.unr = phi i64 [ %.2608812814.ph, %B2842.preheader186 ], [ %.2615.prol, %B2842.prol ]
  %221 = sub nsw i64 %.2608812814.ph, %.61
  %222 = icmp ugt i64 %221, -8
  br i1 %222, label %B2972.preheader, label %B2842.preheader216

B2842.preheader216:                               ; preds = %B2842.prol.loopexit
  br label %B2842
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
  br i1 %cond, label %common.ret, label %entry.if, !prof !22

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
!3 = distinct !{!3, !4, !1}
!4 = !{!"llvm.loop.unroll.runtime.disable"}
!5 = distinct !{!5, !1}
!6 = distinct !{!6, !1}
!7 = distinct !{!7, !8}
!8 = !{!"llvm.loop.unroll.disable"}
!9 = distinct !{!9, !1, !4}
!10 = !{!"branch_weights", i32 4, i32 12}
!11 = distinct !{!11, !1, !4}
!12 = distinct !{!12, !8}
!13 = distinct !{!13, !1, !4}
!14 = distinct !{!14, !1, !4}
!15 = distinct !{!15, !1, !4}
!16 = distinct !{!16, !1, !4}
!17 = distinct !{!17, !1, !4}
!18 = distinct !{!18, !1, !4}
!19 = distinct !{!19, !8}
!20 = distinct !{!20, !1, !4}
!21 = distinct !{!21, !8}
!22 = !{!"branch_weights", i32 49, i32 1}
