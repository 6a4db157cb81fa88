; stmid shipped IR {"made_by": {"llvmlite": "0.50.0", "numba": "0.68.1"}, "sources": {"engine.py": "99e587ec0ab9e0eb435a61d2beaa1a1ee8e28dcd28f0e262aee4cccef3fce044", "engine_layout.py": "b3fbb81ce593dc53ec087ff7421c3e8a25ad70a19b6ca3ea06e8970fb0e4673f"}, "symbol": "cfunc._ZN5stmid3sim6engine10_step_runsB2v1B66c8tJTIeFIjxB2IKSgI4CrvSCKg1MMbCQQPKkLTj8gMEITyVQXZgxD5MoghisCQA_3dE10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a"}
; ModuleID = '_step_runs'
source_filename = "<string>"
target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-i128:128-f80:128-n8:16:32:64-S128"
target triple = "x86_64-unknown-linux-gnu"

@_ZN08NumbaEnv5stmid3sim6engine10_step_runsB2v1B66c8tJTIeFIjxB2IKSgI4CrvSCKg1MMbCQQPKkLTj8gMEITyVQXZgxD5MoghisCQA_3dE10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a = common local_unnamed_addr global ptr null
@PyExc_StopIteration = external global i8
@PyExc_SystemError = external global i8
@".const.unknown error when calling native function" = internal constant [43 x i8] c"unknown error when calling native function\00"
@".const.<numba.core.cpu.CPUContext>" = internal constant [28 x i8] c"<numba.core.cpu.CPUContext>\00"
@_ZN08NumbaEnv5numba7cpython8builtins6ol_min12_3clocals_3e4implB2v3B54c8tJTIeFIjxB2IKSgI4CrvQCk0Z4yRYcWsBAw4hWqFpgsIBZmgA_3dE15StarArgUniTupleIxLi2EE = common local_unnamed_addr global ptr null
@_ZN08NumbaEnv5numba7cpython8builtins6ol_int12_3clocals_3e4implB2v4B54c8tJTIeFIjxB2IKSgI4CrvQCk0Z4yRYcWsBAw4hWqFpgsIBZmgA_3dEd = common local_unnamed_addr global ptr null

; Function Attrs: nofree norecurse nosync nounwind memory(argmem: readwrite)
define noundef range(i32 -1, -2) i32 @_ZN5stmid3sim6engine10_step_runsB2v1B66c8tJTIeFIjxB2IKSgI4CrvSCKg1MMbCQQPKkLTj8gMEITyVQXZgxD5MoghisCQA_3dE10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a(ptr noalias writeonly captures(none) %retptr, ptr noalias readnone captures(none) %excinfo, ptr readonly captures(none) %arg.prm, ptr readonly captures(none) %arg.dims, ptr readonly captures(none) %arg.mech, ptr readonly captures(none) %arg.w_r, ptr readonly captures(none) %arg.job_f, ptr readonly captures(none) %arg.job_i, ptr readonly captures(none) %arg.f0, ptr readonly captures(none) %arg.rows_re, ptr readonly captures(none) %arg.rows_im, ptr readonly captures(none) %arg.plain, ptr readonly captures(none) %arg.trend, ptr readonly captures(none) %arg.dist, ptr readonly captures(none) %arg.noise, ptr captures(none) %arg.log_table, ptr captures(none) %arg.scratch, ptr captures(none) %arg.acc, ptr writeonly captures(none) %arg.crash_at, ptr writeonly captures(none) %arg.crash_peak) local_unnamed_addr #0 {
B0.else.if:
  %.55 = load i64, ptr %arg.dims, align 8
  %.56 = getelementptr i8, ptr %arg.dims, i64 8
  %.57 = load i64, ptr %.56, align 8
  %.58 = getelementptr i8, ptr %arg.dims, i64 16
  %.59 = load i64, ptr %.58, align 8
  %.60 = getelementptr i8, ptr %arg.dims, i64 24
  %.61 = load i64, ptr %.60, align 8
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
  %.4761273.not = icmp slt i64 %.63, 1
  br i1 %.4761273.not, label %common.ret, label %B508.endif.lr.ph

B508.endif.lr.ph:                                 ; preds = %B0.else.if
  %const = bitcast i64 9223372036854775804 to i64
  %arg.scratch149 = ptrtoint ptr %arg.scratch to i64
  %arg.f0150 = ptrtoint ptr %arg.f0 to i64
  %arg.scratch187 = ptrtoint ptr %arg.scratch to i64
  %arg.f0188 = ptrtoint ptr %arg.f0 to i64
  %.64 = getelementptr i8, ptr %arg.dims, i64 40
  %.65 = load i64, ptr %.64, align 8
  %.356.1 = ashr i64 %.61, 1
  %0 = tail call i64 @llvm.smax.i64(i64 %.57, i64 -2)
  %storemerge823 = add i64 %0, 2
  %invariant.gep = getelementptr double, ptr %arg.f0, i64 %.55
  %1 = getelementptr double, ptr %arg.scratch, i64 %.262
  %invariant.gep965 = getelementptr double, ptr %arg.scratch, i64 %.356.1
  %.1502 = fneg double %.186
  %storemerge827 = lshr exact i64 %.312, 3
  %.1790 = icmp slt i64 %.55, -1
  %..320 = select i1 %.1790, i64 0, i64 %.262
  %.2042 = add nsw i64 %.57, 1
  %2 = tail call i64 @llvm.smax.i64(i64 %.57, i64 -1)
  %storemerge828 = add i64 %2, 1
  %const_mat628 = add i64 %const, 3
  %3 = getelementptr double, ptr %arg.scratch, i64 %.327
  %4 = getelementptr double, ptr %3, i64 %.55
  %.2545 = add nsw i64 %.327, %.55
  %5 = getelementptr double, ptr %arg.scratch, i64 %.333
  %.3605 = fneg double %.188
  %6 = mul i64 %.55, -8
  %7 = shl i64 %.270, 3
  %8 = and i64 %7, -64
  %9 = sub i64 %6, %8
  %10 = add i64 %.57, %.55
  %11 = shl i64 %10, 3
  %12 = add i64 %arg.scratch149, 16
  %13 = sub i64 %12, %arg.f0150
  %14 = mul i64 %.263, -8
  %15 = add i64 %0, 3
  %smin = tail call i64 @llvm.smin.i64(i64 %storemerge823, i64 1)
  %16 = sub i64 %15, %smin
  %17 = sub i64 %arg.scratch187, %arg.f0188
  %18 = mul i64 %.263, -8
  %19 = add i64 %.61, -1
  %const_mat = add i64 %const, -12
  %n.vec198 = and i64 %.55, %const_mat
  %n.vec214 = and i64 %.55, %const
  %n.vec160 = and i64 %16, -16
  %ind.end185 = sub i64 %storemerge823, %n.vec160
  %n.vec176 = and i64 %16, -4
  %20 = sub i64 %storemerge823, %n.vec176
  %21 = insertelement <2 x double> poison, double %.194, i64 0
  %22 = shufflevector <2 x double> %21, <2 x double> poison, <2 x i32> zeroinitializer
  %xtraiter240 = and i64 %..320, 3
  %unroll_iter = and i64 %..320, %const
  %n.vec113 = and i64 %storemerge828, -16
  %ind.end = and i64 %storemerge828, 15
  %ind.end147 = sub i64 %.2042, %n.vec113
  %n.vec136 = and i64 %storemerge828, -4
  %23 = and i64 %storemerge828, 3
  %24 = sub i64 %.2042, %n.vec136
  %min.iters.check74 = icmp ult i64 %.55, 4
  %25 = add i64 %11, 159
  %diff.check72 = icmp ult i64 %25, 128
  %or.cond224 = select i1 %min.iters.check74, i1 true, i1 %diff.check72
  %const_mat626 = add i64 %const, -12
  %n.vec81 = and i64 %.55, %const_mat626
  %n.vec97 = and i64 %.55, %const
  %xtraiter250 = and i64 %.61, 3
  %unroll_iter255 = and i64 %.61, %const
  %const_mat627 = add i64 %const, -12
  %n.vec50 = and i64 %.61, %const_mat627
  %n.vec63 = and i64 %.61, %const
  %min.iters.check = icmp ult i64 %.61, 4
  %diff.check = icmp ult i64 %9, 32
  %or.cond225 = select i1 %min.iters.check, i1 true, i1 %diff.check
  %n.vec = and i64 %.61, -4
  %scevgep296 = getelementptr i8, ptr %arg.f0, i64 96
  %26 = shl i64 %.263, 3
  %scevgep330 = getelementptr i8, ptr %arg.f0, i64 32
  %27 = shl i64 %.55, 3
  %28 = add i64 %27, 112
  %scevgep348 = getelementptr i8, ptr %arg.scratch, i64 %28
  %29 = add i64 %27, 96
  %scevgep356 = getelementptr i8, ptr %arg.f0, i64 %29
  %30 = add i64 %.57, %.55
  %31 = shl i64 %30, 3
  %32 = add i64 %31, 40
  %33 = lshr i64 %.270, 3
  %34 = shl i64 %33, 7
  %35 = sub i64 %32, %34
  %scevgep381 = getelementptr i8, ptr %arg.scratch, i64 %35
  %36 = mul i64 %33, 192
  %37 = sub i64 32, %36
  %38 = mul i64 %33, -256
  %39 = sub i64 32, %34
  %40 = shl i64 %33, 6
  %41 = sub i64 32, %40
  %42 = mul i64 %33, -64
  %43 = lshr i64 %storemerge828, 4
  %44 = mul nsw i64 %43, -16
  %45 = shl i64 %.57, 3
  %46 = add i64 %45, %27
  %scevgep417 = getelementptr i8, ptr %arg.scratch, i64 %46
  %47 = lshr i64 %storemerge828, 2
  %48 = mul nsw i64 %47, -4
  %scevgep435 = getelementptr i8, ptr %arg.scratch, i64 %31
  %49 = add i64 %27, 16
  %scevgep441 = getelementptr i8, ptr %arg.scratch, i64 %49
  %50 = add i64 %31, 128
  %scevgep454 = getelementptr i8, ptr %arg.scratch, i64 %50
  %51 = lshr i64 %.55, 2
  %52 = trunc i64 %51 to i61
  %53 = zext i61 %52 to i64
  %54 = mul nsw i64 %53, -4
  %55 = add i64 %31, 88
  %scevgep490 = getelementptr i8, ptr %arg.scratch, i64 %55
  %56 = add i64 %.59, -1
  %57 = shl i64 %.55, 4
  %58 = shl i64 %.57, 3
  %59 = add i64 %57, %58
  %60 = add i64 %59, 56
  %scevgep507 = getelementptr i8, ptr %arg.scratch, i64 %60
  %61 = add i64 %31, 56
  %62 = sub i64 %61, %40
  %scevgep515 = getelementptr i8, ptr %arg.scratch, i64 %62
  %63 = add i64 %31, 32
  %64 = sub i64 %63, %40
  %scevgep523 = getelementptr i8, ptr %arg.scratch, i64 %64
  %65 = shl i64 %.55, 4
  %66 = shl i64 %.57, 3
  %67 = add i64 %65, %66
  %68 = add i64 %67, 32
  %scevgep526 = getelementptr i8, ptr %arg.scratch, i64 %68
  %69 = add i64 %31, 128
  %70 = sub i64 %69, %40
  %scevgep529 = getelementptr i8, ptr %arg.scratch, i64 %70
  %71 = add i64 %31, 88
  %72 = sub i64 %71, %40
  %scevgep545 = getelementptr i8, ptr %arg.scratch, i64 %72
  %73 = shl i64 %.55, 4
  %74 = shl i64 %.57, 3
  %75 = add i64 %73, %74
  %76 = add i64 %75, 88
  %scevgep561 = getelementptr i8, ptr %arg.scratch, i64 %76
  %77 = add i64 %31, 56
  %78 = sub i64 %77, %40
  %scevgep577 = getelementptr i8, ptr %arg.scratch, i64 %78
  %scevgep593 = getelementptr i8, ptr %arg.rows_im, i64 24
  %79 = shl i64 %.59, 3
  %scevgep603 = getelementptr i8, ptr %arg.rows_re, i64 24
  %80 = add i64 %31, 32
  %81 = sub i64 %80, %40
  %scevgep623 = getelementptr i8, ptr %arg.scratch, i64 %81
  br label %B508.endif

B848:                                             ; preds = %B848.preheader288, %B848
  %.687848850 = phi i64 [ %.694.7, %B848 ], [ %.687848850.unr, %B848.preheader288 ]
  %82 = shl i64 %.687848850, 3
  %scevgep334 = getelementptr i8, ptr %lsr.iv331, i64 %82
  %scevgep335 = getelementptr i8, ptr %scevgep334, i64 -32
  %.725 = load double, ptr %scevgep335, align 8
  %83 = shl i64 %.687848850, 3
  %sunkaddr = mul i64 %.687848850, 8
  %sunkaddr629 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr
  store double %.725, ptr %sunkaddr629, align 8
  %scevgep338 = getelementptr i8, ptr %lsr.iv331, i64 %83
  %scevgep339 = getelementptr i8, ptr %scevgep338, i64 -24
  %.725.1 = load double, ptr %scevgep339, align 8
  %84 = shl i64 %.687848850, 3
  %sunkaddr630 = mul i64 %.687848850, 8
  %sunkaddr631 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr630
  %sunkaddr632 = getelementptr i8, ptr %sunkaddr631, i64 8
  store double %.725.1, ptr %sunkaddr632, align 8
  %scevgep340 = getelementptr i8, ptr %lsr.iv331, i64 %84
  %scevgep341 = getelementptr i8, ptr %scevgep340, i64 -16
  %.725.2 = load double, ptr %scevgep341, align 8
  %85 = shl i64 %.687848850, 3
  %sunkaddr633 = mul i64 %.687848850, 8
  %sunkaddr634 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr633
  %sunkaddr635 = getelementptr i8, ptr %sunkaddr634, i64 16
  store double %.725.2, ptr %sunkaddr635, align 8
  %scevgep342 = getelementptr i8, ptr %lsr.iv331, i64 %85
  %scevgep343 = getelementptr i8, ptr %scevgep342, i64 -8
  %.725.3 = load double, ptr %scevgep343, align 8
  %86 = shl i64 %.687848850, 3
  %sunkaddr636 = mul i64 %.687848850, 8
  %sunkaddr637 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr636
  %sunkaddr638 = getelementptr i8, ptr %sunkaddr637, i64 24
  store double %.725.3, ptr %sunkaddr638, align 8
  %scevgep333 = getelementptr i8, ptr %lsr.iv331, i64 %86
  %.725.4 = load double, ptr %scevgep333, align 8
  %87 = shl i64 %.687848850, 3
  %sunkaddr639 = mul i64 %.687848850, 8
  %sunkaddr640 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr639
  %sunkaddr641 = getelementptr i8, ptr %sunkaddr640, i64 32
  store double %.725.4, ptr %sunkaddr641, align 8
  %scevgep346 = getelementptr i8, ptr %lsr.iv331, i64 %87
  %scevgep347 = getelementptr i8, ptr %scevgep346, i64 8
  %.725.5 = load double, ptr %scevgep347, align 8
  %88 = shl i64 %.687848850, 3
  %sunkaddr642 = mul i64 %.687848850, 8
  %sunkaddr643 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr642
  %sunkaddr644 = getelementptr i8, ptr %sunkaddr643, i64 40
  store double %.725.5, ptr %sunkaddr644, align 8
  %scevgep344 = getelementptr i8, ptr %lsr.iv331, i64 %88
  %scevgep345 = getelementptr i8, ptr %scevgep344, i64 16
  %.725.6 = load double, ptr %scevgep345, align 8
  %89 = shl i64 %.687848850, 3
  %sunkaddr645 = mul i64 %.687848850, 8
  %sunkaddr646 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr645
  %sunkaddr647 = getelementptr i8, ptr %sunkaddr646, i64 48
  store double %.725.6, ptr %sunkaddr647, align 8
  %.694.7 = add nuw nsw i64 %.687848850, 8
  %scevgep336 = getelementptr i8, ptr %lsr.iv331, i64 %89
  %scevgep337 = getelementptr i8, ptr %scevgep336, i64 24
  %.725.7 = load double, ptr %scevgep337, align 8
  %sunkaddr648 = mul i64 %.687848850, 8
  %sunkaddr649 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr648
  %sunkaddr650 = getelementptr i8, ptr %sunkaddr649, i64 56
  store double %.725.7, ptr %sunkaddr650, align 8
  %exitcond.not.7 = icmp eq i64 %.55, %.694.7
  br i1 %exitcond.not.7, label %B892.endif, label %B848, !llvm.loop !0

B930:                                             ; preds = %B930.preheader, %B930
  %lsr.iv373 = phi i64 [ %395, %B930.preheader ], [ %lsr.iv.next374, %B930 ]
  %lsr.iv370 = phi i64 [ %393, %B930.preheader ], [ %lsr.iv.next371, %B930 ]
  %scevgep378 = getelementptr i8, ptr %lsr.iv376, i64 %lsr.iv373
  %.863 = load double, ptr %scevgep378, align 8
  %sunkaddr651 = getelementptr i8, ptr %arg.scratch, i64 %lsr.iv373
  %sunkaddr652 = getelementptr i8, ptr %sunkaddr651, i64 16
  store double %.863, ptr %sunkaddr652, align 8
  %lsr.iv.next371 = add i64 %lsr.iv370, -1
  %lsr.iv.next374 = add i64 %lsr.iv373, 8
  %.817 = icmp sgt i64 %lsr.iv.next371, 1
  br i1 %.817, label %B930, label %B980.endif, !llvm.loop !2

B1038:                                            ; preds = %B1038.lr.ph, %B3906
  %sig_end.2.11121 = phi i64 [ 0, %B1038.lr.ph ], [ %sig_end.3.2, %B3906 ]
  %sig_start.3.11120 = phi i64 [ 0, %B1038.lr.ph ], [ %sig_start.2.2, %B3906 ]
  %kb.4.11119 = phi i64 [ 0, %B1038.lr.ph ], [ %kb.5.2, %B3906 ]
  %b.3.11118 = phi i64 [ 0, %B1038.lr.ph ], [ %b.4.2, %B3906 ]
  %nv.2.11117 = phi double [ 0.000000e+00, %B1038.lr.ph ], [ %.3579, %B3906 ]
  %v.2.11116 = phi double [ %.194, %B1038.lr.ph ], [ %"$phi4528.2.2.2", %B3906 ]
  %s.2.11115 = phi double [ %.521, %B1038.lr.ph ], [ %.1555, %B3906 ]
  %.9919711112 = phi i64 [ 0, %B1038.lr.ph ], [ %.998, %B3906 ]
  %.998 = add nuw nsw i64 %.9919711112, 1
  %.1038 = icmp eq i64 %.9919711112, %sig_end.2.11121
  br i1 %.1038, label %B1052.endif.endif, label %B1330

B1138:                                            ; preds = %B1138.preheader, %B1252.1
  %lsr.iv383 = phi ptr [ %scevgep382, %B1138.preheader ], [ %scevgep384, %B1252.1 ]
  %lsr.iv379 = phi i64 [ %398, %B1138.preheader ], [ %lsr.iv.next380, %B1252.1 ]
  %.1177861863 = phi i64 [ %93, %B1252.1 ], [ %.1177861863.unr, %B1138.preheader ]
  %90 = icmp sgt i64 %.569, 1
  %.1233 = icmp slt i64 %.1177861863, %.569
  %or.cond = select i1 %90, i1 %.1233, i1 false
  %.1236 = sitofp i64 %.1177861863 to double
  br i1 %or.cond, label %B1168, label %B1252

B1168:                                            ; preds = %B1138
  %.1237 = fmul double %.1236, 0x400921FB54442D18
  %.1243 = fdiv double %.1237, %.1239
  %.1244 = tail call double @llvm.cos.f64(double %.1243)
  %.1245 = fsub double 1.000000e+00, %.1244
  %.1246 = fmul double %.1245, 5.000000e-01
  br label %B1252

B1252:                                            ; preds = %B1138, %B1168
  %env.2.4 = phi double [ %.1246, %B1168 ], [ 1.000000e+00, %B1138 ]
  %91 = icmp sgt i64 %.569, 1
  %.1254 = fmul double %.530, %env.2.4
  %.1260 = fmul double %.539, %.1236
  %.1261 = tail call double @llvm.sin.f64(double %.1260)
  %.1262 = fmul double %.1261, %.1254
  %scevgep385 = getelementptr i8, ptr %lsr.iv383, i64 -8
  store double %.1262, ptr %scevgep385, align 8
  %92 = add i64 %.1177861863, 1
  %.1233.1 = icmp slt i64 %92, %.569
  %or.cond.1 = select i1 %91, i1 %.1233.1, i1 false
  %.1236.1 = sitofp i64 %92 to double
  br i1 %or.cond.1, label %B1168.1, label %B1252.1

B1168.1:                                          ; preds = %B1252
  %.1237.1 = fmul double %.1236.1, 0x400921FB54442D18
  %.1243.1 = fdiv double %.1237.1, %.1239
  %.1244.1 = tail call double @llvm.cos.f64(double %.1243.1)
  %.1245.1 = fsub double 1.000000e+00, %.1244.1
  %.1246.1 = fmul double %.1245.1, 5.000000e-01
  br label %B1252.1

B1252.1:                                          ; preds = %B1168.1, %B1252
  %env.2.4.1 = phi double [ %.1246.1, %B1168.1 ], [ 1.000000e+00, %B1252 ]
  %.1254.1 = fmul double %.530, %env.2.4.1
  %.1260.1 = fmul double %.539, %.1236.1
  %.1261.1 = tail call double @llvm.sin.f64(double %.1260.1)
  %.1262.1 = fmul double %.1261.1, %.1254.1
  store double %.1262.1, ptr %lsr.iv383, align 8
  %lsr.iv.next380 = add i64 %lsr.iv379, -2
  %scevgep384 = getelementptr i8, ptr %lsr.iv383, i64 16
  %.1171.1 = icmp sgt i64 %lsr.iv.next380, 2
  %93 = add i64 %92, 1
  br i1 %.1171.1, label %B1138, label %B1330

B1330:                                            ; preds = %B1138.prol.loopexit, %B1052.endif.endif, %B1252.1, %B1038
  %sig_start.2.2 = phi i64 [ %sig_start.3.11120, %B1038 ], [ %sig_end.2.11121, %B1252.1 ], [ %sig_end.2.11121, %B1052.endif.endif ], [ %sig_end.2.11121, %B1138.prol.loopexit ]
  %sig_end.3.2 = phi i64 [ %sig_end.2.11121, %B1038 ], [ %.13.i, %B1252.1 ], [ %.13.i, %B1052.endif.endif ], [ %.13.i, %B1138.prol.loopexit ]
  %94 = icmp eq i64 %.561, 0
  %95 = icmp eq i64 %.65, 0
  %.1284 = add nsw i64 %.9919711112, %.339
  %.1286 = sub i64 %.1284, %sig_start.2.2
  %.1288 = getelementptr double, ptr %arg.scratch, i64 %.1286
  %.1289 = load double, ptr %.1288, align 8
  %.1297 = fadd double %.192, %.1289
  %spec.select = select i1 %94, double %.192, double %.1297
  %spec.select821 = select i1 %94, double %.1289, double 0.000000e+00
  %.1446 = fmul double %.120, %v.2.11116
  br i1 %95, label %B1592, label %B1474.endif

B1534:                                            ; preds = %B1474.endif
  %.1419 = tail call double @llvm.log.f64(double %"$phi1474.2.2.2")
  %.1423 = fadd double %.122, %.1419
  %sunkaddr653 = mul i64 %.5.i, 8
  %sunkaddr654 = getelementptr i8, ptr %arg.log_table, i64 %sunkaddr653
  store double %.1423, ptr %sunkaddr654, align 8
  br label %B1664

B1592:                                            ; preds = %B1330
  %.1451 = fcmp ogt double %.1446, 1.000000e+00
  %"$phi1642.4.2.3" = select i1 %.1451, double %.1446, double 1.000000e+00
  %.1469 = tail call double @llvm.log.f64(double %"$phi1642.4.2.3")
  %.1475 = fadd double %.122, %.1469
  br label %B1664

B1664:                                            ; preds = %B1534, %B1474.endif, %B1592
  %y.4.2 = phi double [ %.1475, %B1592 ], [ %.1412, %B1474.endif ], [ %.1423, %B1534 ]
  %96 = icmp sgt i64 %.57, 0
  %.1481 = fsub double %spec.select, %y.4.2
  %.1489 = fmul double %.128, %.1481
  %.1491 = fadd double %s.2.11115, %.1489
  %.1493 = fmul double %.126, %.1491
  %.1495 = fadd double %spec.select821, %.1493
  %.1504 = fcmp ogt double %.1495, %.1502
  %"$phi1736.2.2.2" = select i1 %.1504, double %.1495, double %.1502
  %.1528 = fcmp olt double %"$phi1736.2.2.2", %.186
  %"$phi1756.2.2.2" = select i1 %.1528, double %"$phi1736.2.2.2", double %.186
  %.1551 = fmul double %.184, %.1481
  %.1555 = fadd double %s.2.11115, %.1551
  store double %"$phi1756.2.2.2", ptr %1, align 8
  br i1 %96, label %B1796, label %B1820.endif

B1796:                                            ; preds = %B1664
  %sunkaddr655 = mul i64 %.263, 8
  %sunkaddr656 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr655
  %.1574 = load double, ptr %sunkaddr656, align 8
  br label %B1820.endif

B1998:                                            ; preds = %B1998.preheader282, %B1998
  %lsr.iv396 = phi ptr [ %lsr.iv394, %B1998.preheader282 ], [ %scevgep397, %B1998 ]
  %.1838869871 = phi i64 [ %.1845.3, %B1998 ], [ 0, %B1998.preheader282 ]
  %97 = phi <4 x double> [ %127, %B1998 ], [ zeroinitializer, %B1998.preheader282 ]
  %98 = phi <4 x double> [ %130, %B1998 ], [ zeroinitializer, %B1998.preheader282 ]
  %sunkaddr657 = mul i64 %.1838869871, 8
  %sunkaddr658 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr657
  %.1874 = load double, ptr %sunkaddr658, align 8
  %99 = load <4 x double>, ptr %lsr.iv396, align 8
  %100 = insertelement <4 x double> poison, double %.1874, i64 0
  %101 = shufflevector <4 x double> %100, <4 x double> poison, <4 x i32> zeroinitializer
  %102 = fmul <4 x double> %101, %99
  %103 = fadd <4 x double> %97, %102
  %scevgep407 = getelementptr i8, ptr %lsr.iv396, i64 32
  %104 = load <4 x double>, ptr %scevgep407, align 8
  %105 = fmul <4 x double> %101, %104
  %106 = fadd <4 x double> %98, %105
  %sunkaddr659 = mul i64 %.1838869871, 8
  %sunkaddr660 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr659
  %sunkaddr661 = getelementptr i8, ptr %sunkaddr660, i64 8
  %.1874.1 = load double, ptr %sunkaddr661, align 8
  %scevgep405 = getelementptr i8, ptr %lsr.iv396, i64 %41
  %scevgep406 = getelementptr i8, ptr %scevgep405, i64 -32
  %107 = load <4 x double>, ptr %scevgep406, align 8
  %108 = insertelement <4 x double> poison, double %.1874.1, i64 0
  %109 = shufflevector <4 x double> %108, <4 x double> poison, <4 x i32> zeroinitializer
  %110 = fmul <4 x double> %109, %107
  %111 = fadd <4 x double> %103, %110
  %scevgep404 = getelementptr i8, ptr %lsr.iv396, i64 %41
  %112 = load <4 x double>, ptr %scevgep404, align 8
  %113 = fmul <4 x double> %109, %112
  %114 = fadd <4 x double> %106, %113
  %sunkaddr662 = mul i64 %.1838869871, 8
  %sunkaddr663 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr662
  %sunkaddr664 = getelementptr i8, ptr %sunkaddr663, i64 16
  %.1874.2 = load double, ptr %sunkaddr664, align 8
  %scevgep402 = getelementptr i8, ptr %lsr.iv396, i64 %39
  %scevgep403 = getelementptr i8, ptr %scevgep402, i64 -32
  %115 = load <4 x double>, ptr %scevgep403, align 8
  %116 = insertelement <4 x double> poison, double %.1874.2, i64 0
  %117 = shufflevector <4 x double> %116, <4 x double> poison, <4 x i32> zeroinitializer
  %118 = fmul <4 x double> %117, %115
  %119 = fadd <4 x double> %111, %118
  %scevgep401 = getelementptr i8, ptr %lsr.iv396, i64 %39
  %120 = load <4 x double>, ptr %scevgep401, align 8
  %121 = fmul <4 x double> %117, %120
  %122 = fadd <4 x double> %114, %121
  %.1845.3 = add nuw nsw i64 %.1838869871, 4
  %sunkaddr665 = mul i64 %.1838869871, 8
  %sunkaddr666 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr665
  %sunkaddr667 = getelementptr i8, ptr %sunkaddr666, i64 24
  %.1874.3 = load double, ptr %sunkaddr667, align 8
  %scevgep399 = getelementptr i8, ptr %lsr.iv396, i64 %37
  %scevgep400 = getelementptr i8, ptr %scevgep399, i64 -32
  %123 = load <4 x double>, ptr %scevgep400, align 8
  %124 = insertelement <4 x double> poison, double %.1874.3, i64 0
  %125 = shufflevector <4 x double> %124, <4 x double> poison, <4 x i32> zeroinitializer
  %126 = fmul <4 x double> %125, %123
  %127 = fadd <4 x double> %119, %126
  %scevgep398 = getelementptr i8, ptr %lsr.iv396, i64 %37
  %128 = load <4 x double>, ptr %scevgep398, align 8
  %129 = fmul <4 x double> %125, %128
  %130 = fadd <4 x double> %122, %129
  %scevgep397 = getelementptr i8, ptr %lsr.iv396, i64 %38
  %niter.ncmp.3 = icmp eq i64 %unroll_iter, %.1845.3
  br i1 %niter.ncmp.3, label %B2306.loopexit.unr-lcssa, label %B1998

B2306.loopexit.unr-lcssa:                         ; preds = %B1998
  %131 = icmp eq i64 %xtraiter240, 0
  br i1 %131, label %B2306, label %B1998.epil.preheader

B1998.epil.preheader:                             ; preds = %B2306.loopexit.unr-lcssa, %B1998.preheader
  %.1838869871.epil.init = phi i64 [ 0, %B1998.preheader ], [ %.1845.3, %B2306.loopexit.unr-lcssa ]
  %.epil.init = phi <4 x double> [ zeroinitializer, %B1998.preheader ], [ %127, %B2306.loopexit.unr-lcssa ]
  %.epil.init242 = phi <4 x double> [ zeroinitializer, %B1998.preheader ], [ %130, %B2306.loopexit.unr-lcssa ]
  %132 = mul i64 %42, %.1838869871.epil.init
  %133 = shl i64 %.1838869871.epil.init, 3
  %scevgep413 = getelementptr i8, ptr %arg.scratch, i64 %133
  br label %B1998.epil

B1998.epil:                                       ; preds = %B1998.epil, %B1998.epil.preheader
  %lsr.iv408 = phi i64 [ %lsr.iv.next409, %B1998.epil ], [ %132, %B1998.epil.preheader ]
  %134 = phi <4 x double> [ %141, %B1998.epil ], [ %.epil.init, %B1998.epil.preheader ]
  %135 = phi <4 x double> [ %144, %B1998.epil ], [ %.epil.init242, %B1998.epil.preheader ]
  %epil.iter = phi i64 [ %epil.iter.next, %B1998.epil ], [ 0, %B1998.epil.preheader ]
  %136 = shl nuw nsw i64 %epil.iter, 3
  %scevgep414 = getelementptr i8, ptr %scevgep413, i64 %136
  %.1874.epil = load double, ptr %scevgep414, align 8
  %scevgep412 = getelementptr i8, ptr %lsr.iv394, i64 %lsr.iv408
  %137 = load <4 x double>, ptr %scevgep412, align 8
  %138 = insertelement <4 x double> poison, double %.1874.epil, i64 0
  %139 = shufflevector <4 x double> %138, <4 x double> poison, <4 x i32> zeroinitializer
  %140 = fmul <4 x double> %139, %137
  %141 = fadd <4 x double> %134, %140
  %scevgep410 = getelementptr i8, ptr %lsr.iv394, i64 %lsr.iv408
  %scevgep411 = getelementptr i8, ptr %scevgep410, i64 32
  %142 = load <4 x double>, ptr %scevgep411, align 8
  %143 = fmul <4 x double> %139, %142
  %144 = fadd <4 x double> %135, %143
  %epil.iter.next = add i64 %epil.iter, 1
  %lsr.iv.next409 = sub i64 %lsr.iv408, %40
  %epil.iter.cmp.not = icmp eq i64 %xtraiter240, %epil.iter.next
  br i1 %epil.iter.cmp.not, label %B2306, label %B1998.epil, !llvm.loop !3

B2306:                                            ; preds = %B1998.epil, %B2306.loopexit.unr-lcssa, %B1926.endif
  %145 = phi <4 x double> [ zeroinitializer, %B1926.endif ], [ %127, %B2306.loopexit.unr-lcssa ], [ %141, %B1998.epil ]
  %146 = phi <4 x double> [ zeroinitializer, %B1926.endif ], [ %130, %B2306.loopexit.unr-lcssa ], [ %144, %B1998.epil ]
  %gep1542 = getelementptr double, ptr %3, i64 %.1692892898
  store <4 x double> %145, ptr %gep1542, align 8
  %.2000 = getelementptr i8, ptr %gep1542, i64 32
  store <4 x double> %146, ptr %.2000, align 8
  %scevgep395 = getelementptr i8, ptr %lsr.iv394, i64 64
  %.1686 = icmp sgt i64 %.1685891899, 1
  br i1 %.1686, label %B1926.endif, label %B2480.endif

B2522:                                            ; preds = %B2522.preheader, %B2522
  %lsr.iv443 = phi ptr [ %scevgep442, %B2522.preheader ], [ %scevgep444, %B2522 ]
  %lsr.iv439 = phi i64 [ %425, %B2522.preheader ], [ %lsr.iv.next440, %B2522 ]
  %scevgep445 = getelementptr i8, ptr %lsr.iv443, i64 -8
  %.2165 = load double, ptr %scevgep445, align 8
  store double %.2165, ptr %lsr.iv443, align 8
  %lsr.iv.next440 = add nsw i64 %lsr.iv439, -1
  %scevgep444 = getelementptr i8, ptr %lsr.iv443, i64 -8
  %.2122 = icmp samesign ugt i64 %lsr.iv.next440, 1
  br i1 %.2122, label %B2522, label %B2566.endif, !llvm.loop !5

B2598:                                            ; preds = %B2598.preheader286, %B2598
  %.2262912914 = phi i64 [ %.2269.7, %B2598 ], [ %.2262912914.unr, %B2598.preheader286 ]
  %147 = shl i64 %.2262912914, 3
  %scevgep502 = getelementptr i8, ptr %scevgep490, i64 %147
  %scevgep503 = getelementptr i8, ptr %scevgep502, i64 -56
  %.2298 = load double, ptr %scevgep503, align 8
  %148 = shl i64 %.2262912914, 3
  %sunkaddr668 = mul i64 %.2262912914, 8
  %sunkaddr669 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr668
  store double %.2298, ptr %sunkaddr669, align 8
  %scevgep504 = getelementptr i8, ptr %scevgep490, i64 %148
  %scevgep505 = getelementptr i8, ptr %scevgep504, i64 -48
  %.2298.1 = load double, ptr %scevgep505, align 8
  %149 = shl i64 %.2262912914, 3
  %sunkaddr670 = mul i64 %.2262912914, 8
  %sunkaddr671 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr670
  %sunkaddr672 = getelementptr i8, ptr %sunkaddr671, i64 8
  store double %.2298.1, ptr %sunkaddr672, align 8
  %scevgep500 = getelementptr i8, ptr %scevgep490, i64 %149
  %scevgep501 = getelementptr i8, ptr %scevgep500, i64 -40
  %.2298.2 = load double, ptr %scevgep501, align 8
  %150 = shl i64 %.2262912914, 3
  %sunkaddr673 = mul i64 %.2262912914, 8
  %sunkaddr674 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr673
  %sunkaddr675 = getelementptr i8, ptr %sunkaddr674, i64 16
  store double %.2298.2, ptr %sunkaddr675, align 8
  %scevgep498 = getelementptr i8, ptr %scevgep490, i64 %150
  %scevgep499 = getelementptr i8, ptr %scevgep498, i64 -32
  %.2298.3 = load double, ptr %scevgep499, align 8
  %151 = shl i64 %.2262912914, 3
  %sunkaddr676 = mul i64 %.2262912914, 8
  %sunkaddr677 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr676
  %sunkaddr678 = getelementptr i8, ptr %sunkaddr677, i64 24
  store double %.2298.3, ptr %sunkaddr678, align 8
  %scevgep496 = getelementptr i8, ptr %scevgep490, i64 %151
  %scevgep497 = getelementptr i8, ptr %scevgep496, i64 -24
  %.2298.4 = load double, ptr %scevgep497, align 8
  %152 = shl i64 %.2262912914, 3
  %sunkaddr679 = mul i64 %.2262912914, 8
  %sunkaddr680 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr679
  %sunkaddr681 = getelementptr i8, ptr %sunkaddr680, i64 32
  store double %.2298.4, ptr %sunkaddr681, align 8
  %scevgep494 = getelementptr i8, ptr %scevgep490, i64 %152
  %scevgep495 = getelementptr i8, ptr %scevgep494, i64 -16
  %.2298.5 = load double, ptr %scevgep495, align 8
  %153 = shl i64 %.2262912914, 3
  %sunkaddr682 = mul i64 %.2262912914, 8
  %sunkaddr683 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr682
  %sunkaddr684 = getelementptr i8, ptr %sunkaddr683, i64 40
  store double %.2298.5, ptr %sunkaddr684, align 8
  %scevgep492 = getelementptr i8, ptr %scevgep490, i64 %153
  %scevgep493 = getelementptr i8, ptr %scevgep492, i64 -8
  %.2298.6 = load double, ptr %scevgep493, align 8
  %154 = shl i64 %.2262912914, 3
  %sunkaddr685 = mul i64 %.2262912914, 8
  %sunkaddr686 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr685
  %sunkaddr687 = getelementptr i8, ptr %sunkaddr686, i64 48
  store double %.2298.6, ptr %sunkaddr687, align 8
  %.2269.7 = add nuw nsw i64 %.2262912914, 8
  %scevgep491 = getelementptr i8, ptr %scevgep490, i64 %154
  %.2298.7 = load double, ptr %scevgep491, align 8
  %sunkaddr688 = mul i64 %.2262912914, 8
  %sunkaddr689 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr688
  %sunkaddr690 = getelementptr i8, ptr %sunkaddr689, i64 56
  store double %.2298.7, ptr %sunkaddr690, align 8
  %exitcond1522.not.7 = icmp eq i64 %.55, %.2269.7
  br i1 %exitcond1522.not.7, label %B2636.endif, label %B2598, !llvm.loop !7

B2720:                                            ; preds = %B2720.outer, %B2774
  %log_peak.2.2923 = phi double [ %log_peak.3.3, %B2774 ], [ %log_peak.2.2923.ph, %B2720.outer ]
  %.2411919921 = phi i64 [ %.2418, %B2774 ], [ %.2411919921.ph, %B2720.outer ]
  %.2418 = add i64 %.2411919921, 1
  %155 = shl i64 %.2411919921, 3
  %scevgep506 = getelementptr i8, ptr %4, i64 %155
  %.2449 = load double, ptr %scevgep506, align 8
  %.2451 = fadd double %.2314, %.2449
  %.2457 = fcmp uno double %.2451, 0.000000e+00
  br i1 %.2457, label %B2792.thread, label %B2774

B2774:                                            ; preds = %B2720
  %.2479 = fcmp ogt double %.2451, %log_peak.2.2923
  %log_peak.3.3 = select i1 %.2479, double %.2451, double %log_peak.2.2923
  %exitcond1523.not = icmp eq i64 %.59, %.2418
  br i1 %exitcond1523.not, label %B2796, label %B2720

B2792.thread:                                     ; preds = %B2720
  %exitcond1523.not7 = icmp eq i64 %56, %.2411919921
  %156 = add i64 %.2411919921, 1
  br i1 %exitcond1523.not7, label %B4534, label %B2720.outer

B2720.outer:                                      ; preds = %B2720.outer.preheader, %B2792.thread
  %bad.2.2924.ph = phi i1 [ true, %B2792.thread ], [ false, %B2720.outer.preheader ]
  %log_peak.2.2923.ph = phi double [ %log_peak.2.2923, %B2792.thread ], [ 0xFFF0000000000000, %B2720.outer.preheader ]
  %.2411919921.ph = phi i64 [ %156, %B2792.thread ], [ 0, %B2720.outer.preheader ]
  br label %B2720

B2796:                                            ; preds = %B2774
  br i1 %bad.2.2924.ph, label %B4534, label %B2808

B2808:                                            ; preds = %B2636.endif, %B2796
  %log_peak.2.2.lcssa1532 = phi double [ %log_peak.3.3, %B2796 ], [ 0xFFF0000000000000, %B2636.endif ]
  %.2521 = fcmp ugt double %log_peak.2.2.lcssa1532, %.190
  br i1 %.2521, label %B4534, label %B2822

B2822:                                            ; preds = %B2808
  %157 = icmp sgt i64 %.61, 7
  br i1 %157, label %B2846.endif, label %B3150.endif

B2862:                                            ; preds = %B2862.preheader, %B2862
  %spread.3.3934 = phi double [ %"$phi3094.3.2.4.3", %B2862 ], [ 0.000000e+00, %B2862.preheader ]
  %.2656930932 = phi i64 [ %.2663.3, %B2862 ], [ 0, %B2862.preheader ]
  %158 = shl i64 %.2656930932, 3
  %scevgep513 = getelementptr i8, ptr %scevgep507, i64 %158
  %scevgep514 = getelementptr i8, ptr %scevgep513, i64 -24
  %.2698 = load double, ptr %scevgep514, align 8
  %.2700 = fadd double %.2314, %.2698
  %.2702 = fsub double %.2700, %.2552
  %159 = shl i64 %.2656930932, 3
  %scevgep521 = getelementptr i8, ptr %scevgep515, i64 %159
  %scevgep522 = getelementptr i8, ptr %scevgep521, i64 -24
  store double %.2702, ptr %scevgep522, align 8
  %.2713 = fcmp ogt double %.2702, 0.000000e+00
  %.2723 = fneg double %.2702
  %"$phi3074.3.2.4" = select i1 %.2713, double %.2702, double %.2723
  %.2737 = fcmp ogt double %spread.3.3934, %"$phi3074.3.2.4"
  %"$phi3094.3.2.4" = select i1 %.2737, double %spread.3.3934, double %"$phi3074.3.2.4"
  %160 = shl i64 %.2656930932, 3
  %scevgep511 = getelementptr i8, ptr %scevgep507, i64 %160
  %scevgep512 = getelementptr i8, ptr %scevgep511, i64 -16
  %.2698.1 = load double, ptr %scevgep512, align 8
  %.2700.1 = fadd double %.2314, %.2698.1
  %.2702.1 = fsub double %.2700.1, %.2552
  %161 = shl i64 %.2656930932, 3
  %scevgep519 = getelementptr i8, ptr %scevgep515, i64 %161
  %scevgep520 = getelementptr i8, ptr %scevgep519, i64 -16
  store double %.2702.1, ptr %scevgep520, align 8
  %.2713.1 = fcmp ogt double %.2702.1, 0.000000e+00
  %.2723.1 = fneg double %.2702.1
  %"$phi3074.3.2.4.1" = select i1 %.2713.1, double %.2702.1, double %.2723.1
  %.2737.1 = fcmp ogt double %"$phi3094.3.2.4", %"$phi3074.3.2.4.1"
  %"$phi3094.3.2.4.1" = select i1 %.2737.1, double %"$phi3094.3.2.4", double %"$phi3074.3.2.4.1"
  %162 = shl i64 %.2656930932, 3
  %scevgep509 = getelementptr i8, ptr %scevgep507, i64 %162
  %scevgep510 = getelementptr i8, ptr %scevgep509, i64 -8
  %.2698.2 = load double, ptr %scevgep510, align 8
  %.2700.2 = fadd double %.2314, %.2698.2
  %.2702.2 = fsub double %.2700.2, %.2552
  %163 = shl i64 %.2656930932, 3
  %scevgep517 = getelementptr i8, ptr %scevgep515, i64 %163
  %scevgep518 = getelementptr i8, ptr %scevgep517, i64 -8
  store double %.2702.2, ptr %scevgep518, align 8
  %.2713.2 = fcmp ogt double %.2702.2, 0.000000e+00
  %.2723.2 = fneg double %.2702.2
  %"$phi3074.3.2.4.2" = select i1 %.2713.2, double %.2702.2, double %.2723.2
  %.2737.2 = fcmp ogt double %"$phi3094.3.2.4.1", %"$phi3074.3.2.4.2"
  %"$phi3094.3.2.4.2" = select i1 %.2737.2, double %"$phi3094.3.2.4.1", double %"$phi3074.3.2.4.2"
  %.2663.3 = add nuw nsw i64 %.2656930932, 4
  %164 = shl i64 %.2656930932, 3
  %scevgep508 = getelementptr i8, ptr %scevgep507, i64 %164
  %.2698.3 = load double, ptr %scevgep508, align 8
  %.2700.3 = fadd double %.2314, %.2698.3
  %.2702.3 = fsub double %.2700.3, %.2552
  %scevgep516 = getelementptr i8, ptr %scevgep515, i64 %164
  store double %.2702.3, ptr %scevgep516, align 8
  %.2713.3 = fcmp ogt double %.2702.3, 0.000000e+00
  %.2723.3 = fneg double %.2702.3
  %"$phi3074.3.2.4.3" = select i1 %.2713.3, double %.2702.3, double %.2723.3
  %.2737.3 = fcmp ogt double %"$phi3094.3.2.4.2", %"$phi3074.3.2.4.3"
  %"$phi3094.3.2.4.3" = select i1 %.2737.3, double %"$phi3094.3.2.4.2", double %"$phi3074.3.2.4.3"
  %niter256.ncmp.3 = icmp eq i64 %unroll_iter255, %.2663.3
  br i1 %niter256.ncmp.3, label %B3088.unr-lcssa, label %B2862

B3088.unr-lcssa:                                  ; preds = %B2862
  %165 = icmp eq i64 %xtraiter250, 0
  br i1 %165, label %B3088, label %B2862.epil.preheader

B2862.epil.preheader:                             ; preds = %B3088.unr-lcssa, %B2846.endif
  %spread.3.3934.epil.init = phi double [ 0.000000e+00, %B2846.endif ], [ %"$phi3094.3.2.4.3", %B3088.unr-lcssa ]
  %.2656930932.epil.init = phi i64 [ 0, %B2846.endif ], [ %.2663.3, %B3088.unr-lcssa ]
  %166 = shl i64 %.2656930932.epil.init, 3
  %scevgep524 = getelementptr i8, ptr %scevgep523, i64 %166
  %scevgep527 = getelementptr i8, ptr %scevgep526, i64 %166
  br label %B2862.epil

B2862.epil:                                       ; preds = %B2862.epil, %B2862.epil.preheader
  %spread.3.3934.epil = phi double [ %spread.3.3934.epil.init, %B2862.epil.preheader ], [ %"$phi3094.3.2.4.epil", %B2862.epil ]
  %epil.iter251 = phi i64 [ 0, %B2862.epil.preheader ], [ %epil.iter251.next, %B2862.epil ]
  %167 = shl nuw nsw i64 %epil.iter251, 3
  %scevgep528 = getelementptr i8, ptr %scevgep527, i64 %167
  %.2698.epil = load double, ptr %scevgep528, align 8
  %.2700.epil = fadd double %.2314, %.2698.epil
  %.2702.epil = fsub double %.2700.epil, %.2552
  %168 = shl nuw nsw i64 %epil.iter251, 3
  %scevgep525 = getelementptr i8, ptr %scevgep524, i64 %168
  store double %.2702.epil, ptr %scevgep525, align 8
  %.2713.epil = fcmp ogt double %.2702.epil, 0.000000e+00
  %.2723.epil = fneg double %.2702.epil
  %"$phi3074.3.2.4.epil" = select i1 %.2713.epil, double %.2702.epil, double %.2723.epil
  %.2737.epil = fcmp ogt double %spread.3.3934.epil, %"$phi3074.3.2.4.epil"
  %"$phi3094.3.2.4.epil" = select i1 %.2737.epil, double %spread.3.3934.epil, double %"$phi3074.3.2.4.epil"
  %epil.iter251.next = add i64 %epil.iter251, 1
  %epil.iter251.cmp.not = icmp eq i64 %xtraiter250, %epil.iter251.next
  br i1 %epil.iter251.cmp.not, label %B3088, label %B2862.epil, !llvm.loop !8

B3088:                                            ; preds = %B2862.epil, %B3088.unr-lcssa
  %"$phi3094.3.2.4.lcssa" = phi double [ %"$phi3094.3.2.4.3", %B3088.unr-lcssa ], [ %"$phi3094.3.2.4.epil", %B2862.epil ]
  %.2557 = tail call double @llvm.exp.f64(double %.2552)
  %.2773 = fcmp ugt double %"$phi3094.3.2.4.lcssa", 3.125000e-02
  br i1 %.2773, label %B3228.preheader, label %vector.main.loop.iter.check

vector.main.loop.iter.check:                      ; preds = %B3088
  %169 = icmp ult i64 %.61, 16
  br i1 %169, label %vec.epilog.ph, label %vector.ph48

vector.ph48:                                      ; preds = %vector.main.loop.iter.check
  %broadcast.splatinsert51 = insertelement <4 x double> poison, double %.2557, i64 0
  %broadcast.splat52 = shufflevector <4 x double> %broadcast.splatinsert51, <4 x double> poison, <4 x i32> zeroinitializer
  br label %vector.body53

vector.body53:                                    ; preds = %vector.body53, %vector.ph48
  %index54 = phi i64 [ 0, %vector.ph48 ], [ %index.next59, %vector.body53 ]
  %170 = shl i64 %index54, 3
  %scevgep535 = getelementptr i8, ptr %scevgep529, i64 %170
  %scevgep536 = getelementptr i8, ptr %scevgep535, i64 -96
  %171 = shl i64 %index54, 3
  %scevgep533 = getelementptr i8, ptr %scevgep529, i64 %171
  %scevgep534 = getelementptr i8, ptr %scevgep533, i64 -64
  %172 = shl i64 %index54, 3
  %scevgep531 = getelementptr i8, ptr %scevgep529, i64 %172
  %scevgep532 = getelementptr i8, ptr %scevgep531, i64 -32
  %173 = shl i64 %index54, 3
  %scevgep530 = getelementptr i8, ptr %scevgep529, i64 %173
  %wide.load55 = load <4 x double>, ptr %scevgep536, align 8
  %wide.load56 = load <4 x double>, ptr %scevgep534, align 8
  %wide.load57 = load <4 x double>, ptr %scevgep532, align 8
  %wide.load58 = load <4 x double>, ptr %scevgep530, align 8
  %174 = fmul <4 x double> %wide.load55, splat (double 0x3F2A01A01A01A01A)
  %175 = fmul <4 x double> %wide.load56, splat (double 0x3F2A01A01A01A01A)
  %176 = fmul <4 x double> %wide.load57, splat (double 0x3F2A01A01A01A01A)
  %177 = fmul <4 x double> %wide.load58, splat (double 0x3F2A01A01A01A01A)
  %178 = fadd <4 x double> %174, splat (double 0x3F56C16C16C16C17)
  %179 = fadd <4 x double> %175, splat (double 0x3F56C16C16C16C17)
  %180 = fadd <4 x double> %176, splat (double 0x3F56C16C16C16C17)
  %181 = fadd <4 x double> %177, splat (double 0x3F56C16C16C16C17)
  %182 = fmul <4 x double> %wide.load55, %178
  %183 = fmul <4 x double> %wide.load56, %179
  %184 = fmul <4 x double> %wide.load57, %180
  %185 = fmul <4 x double> %wide.load58, %181
  %186 = fadd <4 x double> %182, splat (double 0x3F81111111111111)
  %187 = fadd <4 x double> %183, splat (double 0x3F81111111111111)
  %188 = fadd <4 x double> %184, splat (double 0x3F81111111111111)
  %189 = fadd <4 x double> %185, splat (double 0x3F81111111111111)
  %190 = fmul <4 x double> %wide.load55, %186
  %191 = fmul <4 x double> %wide.load56, %187
  %192 = fmul <4 x double> %wide.load57, %188
  %193 = fmul <4 x double> %wide.load58, %189
  %194 = fadd <4 x double> %190, splat (double 0x3FA5555555555555)
  %195 = fadd <4 x double> %191, splat (double 0x3FA5555555555555)
  %196 = fadd <4 x double> %192, splat (double 0x3FA5555555555555)
  %197 = fadd <4 x double> %193, splat (double 0x3FA5555555555555)
  %198 = fmul <4 x double> %wide.load55, %194
  %199 = fmul <4 x double> %wide.load56, %195
  %200 = fmul <4 x double> %wide.load57, %196
  %201 = fmul <4 x double> %wide.load58, %197
  %202 = fadd <4 x double> %198, splat (double 0x3FC5555555555555)
  %203 = fadd <4 x double> %199, splat (double 0x3FC5555555555555)
  %204 = fadd <4 x double> %200, splat (double 0x3FC5555555555555)
  %205 = fadd <4 x double> %201, splat (double 0x3FC5555555555555)
  %206 = fmul <4 x double> %wide.load55, %202
  %207 = fmul <4 x double> %wide.load56, %203
  %208 = fmul <4 x double> %wide.load57, %204
  %209 = fmul <4 x double> %wide.load58, %205
  %210 = fadd <4 x double> %206, splat (double 5.000000e-01)
  %211 = fadd <4 x double> %207, splat (double 5.000000e-01)
  %212 = fadd <4 x double> %208, splat (double 5.000000e-01)
  %213 = fadd <4 x double> %209, splat (double 5.000000e-01)
  %214 = fmul <4 x double> %wide.load55, %210
  %215 = fmul <4 x double> %wide.load56, %211
  %216 = fmul <4 x double> %wide.load57, %212
  %217 = fmul <4 x double> %wide.load58, %213
  %218 = fadd <4 x double> %214, splat (double 1.000000e+00)
  %219 = fadd <4 x double> %215, splat (double 1.000000e+00)
  %220 = fadd <4 x double> %216, splat (double 1.000000e+00)
  %221 = fadd <4 x double> %217, splat (double 1.000000e+00)
  %222 = fmul <4 x double> %wide.load55, %218
  %223 = fmul <4 x double> %wide.load56, %219
  %224 = fmul <4 x double> %wide.load57, %220
  %225 = fmul <4 x double> %wide.load58, %221
  %226 = fmul <4 x double> %broadcast.splat52, %222
  %227 = fmul <4 x double> %broadcast.splat52, %223
  %228 = fmul <4 x double> %broadcast.splat52, %224
  %229 = fmul <4 x double> %broadcast.splat52, %225
  %230 = fadd <4 x double> %broadcast.splat52, %226
  %231 = fadd <4 x double> %broadcast.splat52, %227
  %232 = fadd <4 x double> %broadcast.splat52, %228
  %233 = fadd <4 x double> %broadcast.splat52, %229
  store <4 x double> %230, ptr %scevgep536, align 8
  store <4 x double> %231, ptr %scevgep534, align 8
  store <4 x double> %232, ptr %scevgep532, align 8
  store <4 x double> %233, ptr %scevgep530, align 8
  %index.next59 = add nuw i64 %index54, 16
  %234 = icmp eq i64 %n.vec50, %index.next59
  br i1 %234, label %middle.block60, label %vector.body53, !llvm.loop !9

middle.block60:                                   ; preds = %vector.body53
  %235 = icmp eq i64 %.61, %n.vec50
  br i1 %235, label %B3262.preheader, label %vec.epilog.iter.check

vec.epilog.iter.check:                            ; preds = %middle.block60
  %236 = and i64 %.61, 12
  %237 = icmp eq i64 %236, 0
  br i1 %237, label %B3098.preheader, label %vec.epilog.ph, !prof !10

vec.epilog.ph:                                    ; preds = %vector.main.loop.iter.check, %vec.epilog.iter.check
  %vec.epilog.resume.val = phi i64 [ %n.vec50, %vec.epilog.iter.check ], [ 0, %vector.main.loop.iter.check ]
  %broadcast.splatinsert64 = insertelement <4 x double> poison, double %.2557, i64 0
  %broadcast.splat65 = shufflevector <4 x double> %broadcast.splatinsert64, <4 x double> poison, <4 x i32> zeroinitializer
  br label %vec.epilog.vector.body

vec.epilog.vector.body:                           ; preds = %vec.epilog.vector.body, %vec.epilog.ph
  %index66 = phi i64 [ %vec.epilog.resume.val, %vec.epilog.ph ], [ %index.next68, %vec.epilog.vector.body ]
  %238 = shl i64 %index66, 3
  %scevgep537 = getelementptr i8, ptr %5, i64 %238
  %wide.load67 = load <4 x double>, ptr %scevgep537, align 8
  %239 = fmul <4 x double> %wide.load67, splat (double 0x3F2A01A01A01A01A)
  %240 = fadd <4 x double> %239, splat (double 0x3F56C16C16C16C17)
  %241 = fmul <4 x double> %wide.load67, %240
  %242 = fadd <4 x double> %241, splat (double 0x3F81111111111111)
  %243 = fmul <4 x double> %wide.load67, %242
  %244 = fadd <4 x double> %243, splat (double 0x3FA5555555555555)
  %245 = fmul <4 x double> %wide.load67, %244
  %246 = fadd <4 x double> %245, splat (double 0x3FC5555555555555)
  %247 = fmul <4 x double> %wide.load67, %246
  %248 = fadd <4 x double> %247, splat (double 5.000000e-01)
  %249 = fmul <4 x double> %wide.load67, %248
  %250 = fadd <4 x double> %249, splat (double 1.000000e+00)
  %251 = fmul <4 x double> %wide.load67, %250
  %252 = fmul <4 x double> %broadcast.splat65, %251
  %253 = fadd <4 x double> %broadcast.splat65, %252
  store <4 x double> %253, ptr %scevgep537, align 8
  %index.next68 = add nuw i64 %index66, 4
  %254 = icmp eq i64 %unroll_iter255, %index.next68
  br i1 %254, label %vec.epilog.middle.block, label %vec.epilog.vector.body, !llvm.loop !11

vec.epilog.middle.block:                          ; preds = %vec.epilog.vector.body
  %255 = icmp eq i64 %.61, %n.vec63
  br i1 %255, label %B3262.preheader, label %B3098.preheader

B3098.preheader:                                  ; preds = %vec.epilog.iter.check, %vec.epilog.middle.block
  %.2865939941.ph = phi i64 [ %n.vec50, %vec.epilog.iter.check ], [ %n.vec63, %vec.epilog.middle.block ]
  br label %B3098

B3098:                                            ; preds = %B3098.preheader, %B3098
  %.2865939941 = phi i64 [ %.2872, %B3098 ], [ %.2865939941.ph, %B3098.preheader ]
  %.2872 = add nuw nsw i64 %.2865939941, 1
  %256 = shl i64 %.2865939941, 3
  %scevgep538 = getelementptr i8, ptr %5, i64 %256
  %.2902 = load double, ptr %scevgep538, align 8
  %.2903 = fmul double %.2902, 0x3F2A01A01A01A01A
  %.2904 = fadd double %.2903, 0x3F56C16C16C16C17
  %.2905 = fmul double %.2902, %.2904
  %.2906 = fadd double %.2905, 0x3F81111111111111
  %.2907 = fmul double %.2902, %.2906
  %.2908 = fadd double %.2907, 0x3FA5555555555555
  %.2909 = fmul double %.2902, %.2908
  %.2910 = fadd double %.2909, 0x3FC5555555555555
  %.2911 = fmul double %.2902, %.2910
  %.2912 = fadd double %.2911, 5.000000e-01
  %.2913 = fmul double %.2902, %.2912
  %.2914 = fadd double %.2913, 1.000000e+00
  %.2915 = fmul double %.2902, %.2914
  %.2917 = fmul double %.2557, %.2915
  %.2919 = fadd double %.2557, %.2917
  store double %.2919, ptr %scevgep538, align 8
  %exitcond1525.not = icmp eq i64 %.61, %.2872
  br i1 %exitcond1525.not, label %B3262.preheader, label %B3098, !llvm.loop !12

B3228:                                            ; preds = %B3228.preheader284, %B3228
  %.3017946948 = phi i64 [ %.3024.7, %B3228 ], [ %.3017946948.unr, %B3228.preheader284 ]
  %257 = shl i64 %.3017946948, 3
  %scevgep573 = getelementptr i8, ptr %scevgep561, i64 %257
  %scevgep574 = getelementptr i8, ptr %scevgep573, i64 -56
  %.3055 = load double, ptr %scevgep574, align 8
  %.3057 = fadd double %.2314, %.3055
  %.3058 = tail call double @llvm.exp.f64(double %.3057)
  %258 = shl i64 %.3017946948, 3
  %scevgep557 = getelementptr i8, ptr %scevgep545, i64 %258
  %scevgep558 = getelementptr i8, ptr %scevgep557, i64 -56
  store double %.3058, ptr %scevgep558, align 8
  %scevgep575 = getelementptr i8, ptr %scevgep561, i64 %258
  %scevgep576 = getelementptr i8, ptr %scevgep575, i64 -48
  %.3055.1 = load double, ptr %scevgep576, align 8
  %.3057.1 = fadd double %.2314, %.3055.1
  %.3058.1 = tail call double @llvm.exp.f64(double %.3057.1)
  %259 = shl i64 %.3017946948, 3
  %scevgep559 = getelementptr i8, ptr %scevgep545, i64 %259
  %scevgep560 = getelementptr i8, ptr %scevgep559, i64 -48
  store double %.3058.1, ptr %scevgep560, align 8
  %scevgep571 = getelementptr i8, ptr %scevgep561, i64 %259
  %scevgep572 = getelementptr i8, ptr %scevgep571, i64 -40
  %.3055.2 = load double, ptr %scevgep572, align 8
  %.3057.2 = fadd double %.2314, %.3055.2
  %.3058.2 = tail call double @llvm.exp.f64(double %.3057.2)
  %260 = shl i64 %.3017946948, 3
  %scevgep555 = getelementptr i8, ptr %scevgep545, i64 %260
  %scevgep556 = getelementptr i8, ptr %scevgep555, i64 -40
  store double %.3058.2, ptr %scevgep556, align 8
  %scevgep569 = getelementptr i8, ptr %scevgep561, i64 %260
  %scevgep570 = getelementptr i8, ptr %scevgep569, i64 -32
  %.3055.3 = load double, ptr %scevgep570, align 8
  %.3057.3 = fadd double %.2314, %.3055.3
  %.3058.3 = tail call double @llvm.exp.f64(double %.3057.3)
  %261 = shl i64 %.3017946948, 3
  %scevgep553 = getelementptr i8, ptr %scevgep545, i64 %261
  %scevgep554 = getelementptr i8, ptr %scevgep553, i64 -32
  store double %.3058.3, ptr %scevgep554, align 8
  %scevgep567 = getelementptr i8, ptr %scevgep561, i64 %261
  %scevgep568 = getelementptr i8, ptr %scevgep567, i64 -24
  %.3055.4 = load double, ptr %scevgep568, align 8
  %.3057.4 = fadd double %.2314, %.3055.4
  %.3058.4 = tail call double @llvm.exp.f64(double %.3057.4)
  %262 = shl i64 %.3017946948, 3
  %scevgep551 = getelementptr i8, ptr %scevgep545, i64 %262
  %scevgep552 = getelementptr i8, ptr %scevgep551, i64 -24
  store double %.3058.4, ptr %scevgep552, align 8
  %scevgep565 = getelementptr i8, ptr %scevgep561, i64 %262
  %scevgep566 = getelementptr i8, ptr %scevgep565, i64 -16
  %.3055.5 = load double, ptr %scevgep566, align 8
  %.3057.5 = fadd double %.2314, %.3055.5
  %.3058.5 = tail call double @llvm.exp.f64(double %.3057.5)
  %263 = shl i64 %.3017946948, 3
  %scevgep549 = getelementptr i8, ptr %scevgep545, i64 %263
  %scevgep550 = getelementptr i8, ptr %scevgep549, i64 -16
  store double %.3058.5, ptr %scevgep550, align 8
  %scevgep563 = getelementptr i8, ptr %scevgep561, i64 %263
  %scevgep564 = getelementptr i8, ptr %scevgep563, i64 -8
  %.3055.6 = load double, ptr %scevgep564, align 8
  %.3057.6 = fadd double %.2314, %.3055.6
  %.3058.6 = tail call double @llvm.exp.f64(double %.3057.6)
  %264 = shl i64 %.3017946948, 3
  %scevgep547 = getelementptr i8, ptr %scevgep545, i64 %264
  %scevgep548 = getelementptr i8, ptr %scevgep547, i64 -8
  store double %.3058.6, ptr %scevgep548, align 8
  %.3024.7 = add nuw nsw i64 %.3017946948, 8
  %scevgep562 = getelementptr i8, ptr %scevgep561, i64 %264
  %.3055.7 = load double, ptr %scevgep562, align 8
  %.3057.7 = fadd double %.2314, %.3055.7
  %.3058.7 = tail call double @llvm.exp.f64(double %.3057.7)
  %265 = shl i64 %.3017946948, 3
  %scevgep546 = getelementptr i8, ptr %scevgep545, i64 %265
  store double %.3058.7, ptr %scevgep546, align 8
  %exitcond1526.not.7 = icmp eq i64 %.61, %.3024.7
  br i1 %exitcond1526.not.7, label %B3262.preheader, label %B3228, !llvm.loop !13

B3262.preheader:                                  ; preds = %B3098, %B3228, %B3228.prol.loopexit, %middle.block60, %vec.epilog.middle.block, %middle.block
  %266 = icmp ult i64 %19, 3
  br i1 %266, label %B3262.epil.preheader, label %B3262.preheader283

B3262.preheader283:                               ; preds = %B3262.preheader
  br label %B3262

B3262:                                            ; preds = %B3262.preheader283, %B3262
  %acc_v.2.2957 = phi double [ %.3208.3, %B3262 ], [ 0.000000e+00, %B3262.preheader283 ]
  %.3166953955 = phi i64 [ %.3173.3, %B3262 ], [ 0, %B3262.preheader283 ]
  %267 = phi <2 x double> [ %303, %B3262 ], [ zeroinitializer, %B3262.preheader283 ]
  %268 = shl i64 %.3166953955, 3
  %scevgep583 = getelementptr i8, ptr %scevgep577, i64 %268
  %scevgep584 = getelementptr i8, ptr %scevgep583, i64 -24
  %.3202 = load double, ptr %scevgep584, align 8
  %sunkaddr691 = mul i64 %.3166953955, 8
  %sunkaddr692 = getelementptr i8, ptr %arg.w_r, i64 %sunkaddr691
  %.3205 = load double, ptr %sunkaddr692, align 8
  %.3206 = fmul double %.3202, %.3205
  %.3208 = fadd double %acc_v.2.2957, %.3206
  %269 = shl i64 %.3166953955, 3
  %scevgep611 = getelementptr i8, ptr %lsr.iv604, i64 %269
  %scevgep612 = getelementptr i8, ptr %scevgep611, i64 -24
  %.3217 = load double, ptr %scevgep612, align 8
  %270 = shl i64 %.3166953955, 3
  %scevgep601 = getelementptr i8, ptr %lsr.iv594, i64 %270
  %scevgep602 = getelementptr i8, ptr %scevgep601, i64 -24
  %.3229 = load double, ptr %scevgep602, align 8
  %271 = insertelement <2 x double> poison, double %.3202, i64 0
  %272 = shufflevector <2 x double> %271, <2 x double> poison, <2 x i32> zeroinitializer
  %273 = insertelement <2 x double> poison, double %.3217, i64 0
  %274 = insertelement <2 x double> %273, double %.3229, i64 1
  %275 = fmul <2 x double> %272, %274
  %276 = fadd <2 x double> %267, %275
  %277 = shl i64 %.3166953955, 3
  %scevgep581 = getelementptr i8, ptr %scevgep577, i64 %277
  %scevgep582 = getelementptr i8, ptr %scevgep581, i64 -16
  %.3202.1 = load double, ptr %scevgep582, align 8
  %sunkaddr693 = mul i64 %.3166953955, 8
  %sunkaddr694 = getelementptr i8, ptr %arg.w_r, i64 %sunkaddr693
  %sunkaddr695 = getelementptr i8, ptr %sunkaddr694, i64 8
  %.3205.1 = load double, ptr %sunkaddr695, align 8
  %.3206.1 = fmul double %.3202.1, %.3205.1
  %.3208.1 = fadd double %.3208, %.3206.1
  %278 = shl i64 %.3166953955, 3
  %scevgep609 = getelementptr i8, ptr %lsr.iv604, i64 %278
  %scevgep610 = getelementptr i8, ptr %scevgep609, i64 -16
  %.3217.1 = load double, ptr %scevgep610, align 8
  %279 = shl i64 %.3166953955, 3
  %scevgep599 = getelementptr i8, ptr %lsr.iv594, i64 %279
  %scevgep600 = getelementptr i8, ptr %scevgep599, i64 -16
  %.3229.1 = load double, ptr %scevgep600, align 8
  %280 = insertelement <2 x double> poison, double %.3202.1, i64 0
  %281 = shufflevector <2 x double> %280, <2 x double> poison, <2 x i32> zeroinitializer
  %282 = insertelement <2 x double> poison, double %.3217.1, i64 0
  %283 = insertelement <2 x double> %282, double %.3229.1, i64 1
  %284 = fmul <2 x double> %281, %283
  %285 = fadd <2 x double> %276, %284
  %286 = shl i64 %.3166953955, 3
  %scevgep579 = getelementptr i8, ptr %scevgep577, i64 %286
  %scevgep580 = getelementptr i8, ptr %scevgep579, i64 -8
  %.3202.2 = load double, ptr %scevgep580, align 8
  %sunkaddr696 = mul i64 %.3166953955, 8
  %sunkaddr697 = getelementptr i8, ptr %arg.w_r, i64 %sunkaddr696
  %sunkaddr698 = getelementptr i8, ptr %sunkaddr697, i64 16
  %.3205.2 = load double, ptr %sunkaddr698, align 8
  %.3206.2 = fmul double %.3202.2, %.3205.2
  %.3208.2 = fadd double %.3208.1, %.3206.2
  %287 = shl i64 %.3166953955, 3
  %scevgep607 = getelementptr i8, ptr %lsr.iv604, i64 %287
  %scevgep608 = getelementptr i8, ptr %scevgep607, i64 -8
  %.3217.2 = load double, ptr %scevgep608, align 8
  %288 = shl i64 %.3166953955, 3
  %scevgep597 = getelementptr i8, ptr %lsr.iv594, i64 %288
  %scevgep598 = getelementptr i8, ptr %scevgep597, i64 -8
  %.3229.2 = load double, ptr %scevgep598, align 8
  %289 = insertelement <2 x double> poison, double %.3202.2, i64 0
  %290 = shufflevector <2 x double> %289, <2 x double> poison, <2 x i32> zeroinitializer
  %291 = insertelement <2 x double> poison, double %.3217.2, i64 0
  %292 = insertelement <2 x double> %291, double %.3229.2, i64 1
  %293 = fmul <2 x double> %290, %292
  %294 = fadd <2 x double> %285, %293
  %.3173.3 = add nuw i64 %.3166953955, 4
  %295 = shl i64 %.3166953955, 3
  %scevgep578 = getelementptr i8, ptr %scevgep577, i64 %295
  %.3202.3 = load double, ptr %scevgep578, align 8
  %sunkaddr699 = mul i64 %.3166953955, 8
  %sunkaddr700 = getelementptr i8, ptr %arg.w_r, i64 %sunkaddr699
  %sunkaddr701 = getelementptr i8, ptr %sunkaddr700, i64 24
  %.3205.3 = load double, ptr %sunkaddr701, align 8
  %.3206.3 = fmul double %.3202.3, %.3205.3
  %.3208.3 = fadd double %.3208.2, %.3206.3
  %296 = shl i64 %.3166953955, 3
  %scevgep606 = getelementptr i8, ptr %lsr.iv604, i64 %296
  %.3217.3 = load double, ptr %scevgep606, align 8
  %297 = shl i64 %.3166953955, 3
  %scevgep596 = getelementptr i8, ptr %lsr.iv594, i64 %297
  %.3229.3 = load double, ptr %scevgep596, align 8
  %298 = insertelement <2 x double> poison, double %.3202.3, i64 0
  %299 = shufflevector <2 x double> %298, <2 x double> poison, <2 x i32> zeroinitializer
  %300 = insertelement <2 x double> poison, double %.3217.3, i64 0
  %301 = insertelement <2 x double> %300, double %.3229.3, i64 1
  %302 = fmul <2 x double> %299, %301
  %303 = fadd <2 x double> %294, %302
  %niter269.ncmp.3 = icmp eq i64 %n.vec, %.3173.3
  br i1 %niter269.ncmp.3, label %B3348.loopexit.unr-lcssa, label %B3262

B3348.loopexit.unr-lcssa:                         ; preds = %B3262
  %304 = and i64 %.61, 3
  %305 = icmp eq i64 %304, 0
  br i1 %305, label %B3348, label %B3262.epil.preheader

B3262.epil.preheader:                             ; preds = %B3348.loopexit.unr-lcssa, %B3262.preheader
  %acc_v.2.2957.epil.init = phi double [ 0.000000e+00, %B3262.preheader ], [ %.3208.3, %B3348.loopexit.unr-lcssa ]
  %.3166953955.epil.init = phi i64 [ 0, %B3262.preheader ], [ %.3173.3, %B3348.loopexit.unr-lcssa ]
  %.epil.init263 = phi <2 x double> [ zeroinitializer, %B3262.preheader ], [ %303, %B3348.loopexit.unr-lcssa ]
  %306 = shl i64 %.3166953955.epil.init, 3
  %scevgep615 = getelementptr i8, ptr %lsr.iv613, i64 %306
  %scevgep619 = getelementptr i8, ptr %lsr.iv617, i64 %306
  %scevgep621 = getelementptr i8, ptr %arg.w_r, i64 %306
  %scevgep624 = getelementptr i8, ptr %scevgep623, i64 %306
  br label %B3262.epil

B3262.epil:                                       ; preds = %B3262.epil, %B3262.epil.preheader
  %acc_v.2.2957.epil = phi double [ %.3208.epil, %B3262.epil ], [ %acc_v.2.2957.epil.init, %B3262.epil.preheader ]
  %307 = phi <2 x double> [ %317, %B3262.epil ], [ %.epil.init263, %B3262.epil.preheader ]
  %epil.iter261 = phi i64 [ %epil.iter261.next, %B3262.epil ], [ 0, %B3262.epil.preheader ]
  %308 = shl nuw nsw i64 %epil.iter261, 3
  %scevgep625 = getelementptr i8, ptr %scevgep624, i64 %308
  %.3202.epil = load double, ptr %scevgep625, align 8
  %309 = shl nuw nsw i64 %epil.iter261, 3
  %scevgep622 = getelementptr i8, ptr %scevgep621, i64 %309
  %.3205.epil = load double, ptr %scevgep622, align 8
  %.3206.epil = fmul double %.3202.epil, %.3205.epil
  %.3208.epil = fadd double %acc_v.2.2957.epil, %.3206.epil
  %310 = shl nuw nsw i64 %epil.iter261, 3
  %scevgep620 = getelementptr i8, ptr %scevgep619, i64 %310
  %.3217.epil = load double, ptr %scevgep620, align 8
  %311 = shl nuw nsw i64 %epil.iter261, 3
  %scevgep616 = getelementptr i8, ptr %scevgep615, i64 %311
  %.3229.epil = load double, ptr %scevgep616, align 8
  %312 = insertelement <2 x double> poison, double %.3202.epil, i64 0
  %313 = shufflevector <2 x double> %312, <2 x double> poison, <2 x i32> zeroinitializer
  %314 = insertelement <2 x double> poison, double %.3217.epil, i64 0
  %315 = insertelement <2 x double> %314, double %.3229.epil, i64 1
  %316 = fmul <2 x double> %313, %315
  %317 = fadd <2 x double> %307, %316
  %epil.iter261.next = add i64 %epil.iter261, 1
  %epil.iter261.cmp.not = icmp eq i64 %xtraiter250, %epil.iter261.next
  br i1 %epil.iter261.cmp.not, label %B3348, label %B3262.epil, !llvm.loop !14

B3348:                                            ; preds = %B3262.epil, %B3348.loopexit.unr-lcssa, %B3150.endif
  %acc_v.2.2.lcssa = phi double [ 0.000000e+00, %B3150.endif ], [ %.3208.3, %B3348.loopexit.unr-lcssa ], [ %.3208.epil, %B3262.epil ]
  %318 = phi <2 x double> [ zeroinitializer, %B3150.endif ], [ %303, %B3348.loopexit.unr-lcssa ], [ %317, %B3262.epil ]
  %.3250.not = icmp slt i64 %.9919711112, %.576
  br i1 %.3250.not, label %B3906, label %B3390

B3390:                                            ; preds = %B3348
  %.3258 = icmp eq i64 %.9919711112, %.576
  br i1 %.3258, label %B3562, label %B3526

B3526:                                            ; preds = %B3390
  %.3278 = icmp eq i64 %kb.4.11119, %.3276
  br i1 %.3278, label %B3540, label %B3552

B3540:                                            ; preds = %B3526
  %.3283 = add nsw i64 %b.3.11118, 1
  br label %B3562

B3552:                                            ; preds = %B3526
  %.3298 = add nsw i64 %kb.4.11119, 1
  br label %B3562

B3562:                                            ; preds = %B3390, %B3552, %B3540
  %b.5.3 = phi i64 [ %b.3.11118, %B3552 ], [ %.3283, %B3540 ], [ %.590, %B3390 ]
  %kb.6.3 = phi i64 [ %.3298, %B3552 ], [ %.597, %B3540 ], [ %.597, %B3390 ]
  %.3305 = shl nsw i64 %kb.6.3, 1
  %.3307 = getelementptr double, ptr %arg.plain, i64 %.3305
  %.3314 = or disjoint i64 %.3305, 1
  %.3316 = getelementptr double, ptr %arg.plain, i64 %.3314
  %.3328.idx = mul i64 %b.5.3, 112
  %.3328 = getelementptr i8, ptr %arg.acc, i64 %.3328.idx
  %.3355 = getelementptr i8, ptr %.3328, i64 16
  %.3356 = load double, ptr %.3355, align 8
  %.3360 = getelementptr double, ptr %arg.trend, i64 %.3305
  %.3371 = getelementptr i8, ptr %.3328, i64 24
  %.3377 = getelementptr double, ptr %arg.trend, i64 %.3314
  %.3389 = fcmp ogt double %v.2.11116, %.196
  %"$phi3912.2.2.3" = select i1 %.3389, double %v.2.11116, double %.196
  %319 = load <2 x double>, ptr %.3307, align 8
  %.3317 = load double, ptr %.3316, align 8
  %320 = load <2 x double>, ptr %.3328, align 8
  %321 = insertelement <2 x double> poison, double %y.4.2, i64 0
  %322 = shufflevector <2 x double> %321, <2 x double> poison, <2 x i32> zeroinitializer
  %323 = insertelement <2 x double> %319, double %.3317, i64 1
  %324 = fmul <2 x double> %322, %323
  %325 = fadd <2 x double> %324, %320
  store <2 x double> %325, ptr %.3328, align 8
  %.3361 = load double, ptr %.3360, align 8
  %.3363 = fmul double %"$phi1756.2.2.2", %.3361
  %.3364 = fadd double %.3356, %.3363
  store double %.3364, ptr %.3355, align 8
  %.3378 = load double, ptr %.3377, align 8
  %326 = load <4 x double>, ptr %.3371, align 8
  %327 = insertelement <4 x double> poison, double %"$phi1756.2.2.2", i64 0
  %328 = shufflevector <2 x double> %319, <2 x double> poison, <4 x i32> <i32 poison, i32 0, i32 1, i32 0>
  %329 = insertelement <4 x double> %328, double %.3378, i64 0
  %.3455 = getelementptr i8, ptr %.3328, i64 56
  %330 = insertelement <2 x double> poison, double %"$phi3912.2.2.3", i64 0
  %331 = insertelement <2 x double> %330, double %nv.2.11117, i64 1
  %332 = fdiv <2 x double> %331, %22
  %333 = extractelement <2 x double> %332, i64 0
  %.3418 = tail call double @llvm.log.f64(double %333)
  %334 = insertelement <4 x double> %327, double %.3418, i64 1
  %335 = shufflevector <2 x double> %332, <2 x double> poison, <4 x i32> <i32 0, i32 poison, i32 poison, i32 poison>
  %336 = shufflevector <4 x double> %334, <4 x double> %335, <4 x i32> <i32 0, i32 1, i32 1, i32 4>
  %337 = fmul <4 x double> %336, %329
  %338 = fadd <4 x double> %326, %337
  store <4 x double> %338, ptr %.3371, align 8
  %339 = load <4 x double>, ptr %.3455, align 8
  %340 = shufflevector <2 x double> %332, <2 x double> %318, <4 x i32> <i32 0, i32 1, i32 1, i32 2>
  %341 = shufflevector <2 x double> %319, <2 x double> poison, <2 x i32> <i32 poison, i32 0>
  %342 = insertelement <2 x double> %341, double %.3317, i64 0
  %343 = shufflevector <2 x double> %342, <2 x double> poison, <4 x i32> <i32 0, i32 1, i32 0, i32 1>
  %344 = fmul <4 x double> %340, %343
  %345 = fadd <4 x double> %344, %339
  store <4 x double> %345, ptr %.3455, align 8
  %.3512 = getelementptr i8, ptr %.3328, i64 88
  %346 = load <2 x double>, ptr %.3512, align 8
  %347 = fmul <2 x double> %318, %342
  %348 = fadd <2 x double> %347, %346
  store <2 x double> %348, ptr %.3512, align 8
  %.3542 = getelementptr i8, ptr %.3328, i64 104
  %.3543 = load double, ptr %.3542, align 8
  %349 = extractelement <2 x double> %318, i64 1
  %.3546 = fmul double %349, %.3317
  %.3551 = fadd double %.3546, %.3543
  store double %.3551, ptr %.3542, align 8
  br label %B3906

B3906:                                            ; preds = %B3562, %B3348
  %b.4.2 = phi i64 [ %b.5.3, %B3562 ], [ %b.3.11118, %B3348 ]
  %kb.5.2 = phi i64 [ %kb.6.3, %B3562 ], [ %kb.4.11119, %B3348 ]
  %.3570 = fmul double %.118, %nv.2.11117
  %.3577 = getelementptr double, ptr %arg.noise, i64 %.2311
  %.3578 = load double, ptr %.3577, align 8
  %.3579 = fadd double %.3570, %.3578
  %.3585 = fmul double %.118, %v.2.11116
  %.3589 = fadd double %.3585, %acc_v.2.2.lcssa
  %.3600 = fadd double %.3589, %.3578
  %.3607 = fcmp ogt double %.3600, %.3605
  %"$phi4508.2.2.2" = select i1 %.3607, double %.3600, double %.3605
  %.3631 = fcmp olt double %"$phi4508.2.2.2", %.188
  %"$phi4528.2.2.2" = select i1 %.3631, double %"$phi4508.2.2.2", double %.188
  %exitcond1528.not = icmp eq i64 %.554, %.998
  br i1 %exitcond1528.not, label %B4538, label %B1038

B4534:                                            ; preds = %B2808, %B2796, %B2792.thread
  %"$phi2848.2.2.1" = phi double [ 0x7FF8000000000000, %B2792.thread ], [ %log_peak.2.2.lcssa1532, %B2808 ], [ 0x7FF8000000000000, %B2796 ]
  %.3732 = getelementptr i64, ptr %arg.crash_at, i64 %.48211481294
  store i64 %.9919711112, ptr %.3732, align 8
  %.3755 = getelementptr double, ptr %arg.crash_peak, i64 %.48211481294
  store double %"$phi2848.2.2.1", ptr %.3755, align 8
  br label %B4538

B4538:                                            ; preds = %B3906, %B980.endif, %B4534
  %scevgep297 = getelementptr i8, ptr %lsr.iv, i64 %26
  %scevgep377 = getelementptr i8, ptr %lsr.iv376, i64 %26
  %scevgep332 = getelementptr i8, ptr %lsr.iv331, i64 %26
  %scevgep358 = getelementptr i8, ptr %lsr.iv357, i64 %26
  %scevgep368 = getelementptr i8, ptr %lsr.iv367, i64 %26
  %scevgep595 = getelementptr i8, ptr %lsr.iv594, i64 %79
  %scevgep605 = getelementptr i8, ptr %lsr.iv604, i64 %79
  %scevgep614 = getelementptr i8, ptr %lsr.iv613, i64 %79
  %scevgep618 = getelementptr i8, ptr %lsr.iv617, i64 %79
  %exitcond1529.not = icmp eq i64 %.489, %.63
  br i1 %exitcond1529.not, label %common.ret, label %B508.endif

common.ret:                                       ; preds = %B4538, %B0.else.if
  store ptr null, ptr %retptr, align 8
  ret i32 0

B508.endif:                                       ; preds = %B508.endif.lr.ph, %B4538
  %lsr.iv617 = phi ptr [ %arg.rows_re, %B508.endif.lr.ph ], [ %scevgep618, %B4538 ]
  %lsr.iv613 = phi ptr [ %arg.rows_im, %B508.endif.lr.ph ], [ %scevgep614, %B4538 ]
  %lsr.iv604 = phi ptr [ %scevgep603, %B508.endif.lr.ph ], [ %scevgep605, %B4538 ]
  %lsr.iv594 = phi ptr [ %scevgep593, %B508.endif.lr.ph ], [ %scevgep595, %B4538 ]
  %lsr.iv376 = phi ptr [ %arg.f0, %B508.endif.lr.ph ], [ %scevgep377, %B4538 ]
  %lsr.iv367 = phi ptr [ %invariant.gep, %B508.endif.lr.ph ], [ %scevgep368, %B4538 ]
  %lsr.iv357 = phi ptr [ %scevgep356, %B508.endif.lr.ph ], [ %scevgep358, %B4538 ]
  %lsr.iv331 = phi ptr [ %scevgep330, %B508.endif.lr.ph ], [ %scevgep332, %B4538 ]
  %lsr.iv = phi ptr [ %scevgep296, %B508.endif.lr.ph ], [ %scevgep297, %B4538 ]
  %.48211481294 = phi i64 [ 0, %B508.endif.lr.ph ], [ %.489, %B4538 ]
  %350 = icmp sgt i64 %.55, 0
  %351 = mul i64 %14, %.48211481294
  %352 = add i64 %13, %351
  %.489 = add nuw nsw i64 %.48211481294, 1
  %.520.idx = mul i64 %.48211481294, 24
  %.520 = getelementptr i8, ptr %arg.job_f, i64 %.520.idx
  %.521 = load double, ptr %.520, align 8
  %.529 = getelementptr i8, ptr %.520, i64 8
  %.530 = load double, ptr %.529, align 8
  %.538 = getelementptr i8, ptr %.520, i64 16
  %.539 = load double, ptr %.538, align 8
  %.546.idx = shl i64 %.48211481294, 6
  %.546 = getelementptr i8, ptr %arg.job_i, i64 %.546.idx
  %.547 = load i64, ptr %.546, align 8
  %.553 = getelementptr i8, ptr %.546, i64 8
  %.554 = load i64, ptr %.553, align 8
  %.560 = getelementptr i8, ptr %.546, i64 16
  %.561 = load i64, ptr %.560, align 8
  %.568 = getelementptr i8, ptr %.546, i64 24
  %.569 = load i64, ptr %.568, align 8
  %.575 = getelementptr i8, ptr %.546, i64 32
  %.576 = load i64, ptr %.575, align 8
  %.582 = getelementptr i8, ptr %.546, i64 40
  %.583 = load i64, ptr %.582, align 8
  %.589 = getelementptr i8, ptr %.546, i64 48
  %.590 = load i64, ptr %.589, align 8
  %.596 = getelementptr i8, ptr %.546, i64 56
  %.597 = load i64, ptr %.596, align 8
  br i1 %350, label %iter.check193, label %B892.endif

iter.check193:                                    ; preds = %B508.endif
  %353 = icmp ult i64 %.55, 4
  %354 = mul i64 %18, %.48211481294
  %355 = add i64 %17, %354
  %diff.check189 = icmp ult i64 %355, 128
  %or.cond222 = select i1 %353, i1 true, i1 %diff.check189
  br i1 %or.cond222, label %B848.preheader, label %vector.main.loop.iter.check195

vector.main.loop.iter.check195:                   ; preds = %iter.check193
  %356 = icmp ult i64 %.55, 16
  br i1 %356, label %vec.epilog.ph212, label %vector.body199.preheader

vector.body199.preheader:                         ; preds = %vector.main.loop.iter.check195
  br label %vector.body199

vector.body199:                                   ; preds = %vector.body199.preheader, %vector.body199
  %index200 = phi i64 [ %index.next205, %vector.body199 ], [ 0, %vector.body199.preheader ]
  %357 = shl i64 %index200, 3
  %scevgep303 = getelementptr i8, ptr %lsr.iv, i64 %357
  %scevgep304 = getelementptr i8, ptr %scevgep303, i64 -96
  %358 = shl i64 %index200, 3
  %scevgep301 = getelementptr i8, ptr %lsr.iv, i64 %358
  %scevgep302 = getelementptr i8, ptr %scevgep301, i64 -64
  %359 = shl i64 %index200, 3
  %scevgep299 = getelementptr i8, ptr %lsr.iv, i64 %359
  %scevgep300 = getelementptr i8, ptr %scevgep299, i64 -32
  %360 = shl i64 %index200, 3
  %scevgep298 = getelementptr i8, ptr %lsr.iv, i64 %360
  %wide.load201 = load <4 x double>, ptr %scevgep304, align 8
  %wide.load202 = load <4 x double>, ptr %scevgep302, align 8
  %wide.load203 = load <4 x double>, ptr %scevgep300, align 8
  %wide.load204 = load <4 x double>, ptr %scevgep298, align 8
  %sunkaddr702 = mul i64 %index200, 8
  %sunkaddr703 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr702
  store <4 x double> %wide.load201, ptr %sunkaddr703, align 8
  %sunkaddr704 = mul i64 %index200, 8
  %sunkaddr705 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr704
  %sunkaddr706 = getelementptr i8, ptr %sunkaddr705, i64 32
  store <4 x double> %wide.load202, ptr %sunkaddr706, align 8
  %sunkaddr707 = mul i64 %index200, 8
  %sunkaddr708 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr707
  %sunkaddr709 = getelementptr i8, ptr %sunkaddr708, i64 64
  store <4 x double> %wide.load203, ptr %sunkaddr709, align 8
  %sunkaddr710 = mul i64 %index200, 8
  %sunkaddr711 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr710
  %sunkaddr712 = getelementptr i8, ptr %sunkaddr711, i64 96
  store <4 x double> %wide.load204, ptr %sunkaddr712, align 8
  %index.next205 = add nuw i64 %index200, 16
  %361 = icmp eq i64 %n.vec198, %index.next205
  br i1 %361, label %middle.block206, label %vector.body199, !llvm.loop !15

middle.block206:                                  ; preds = %vector.body199
  %362 = icmp eq i64 %.55, %n.vec198
  br i1 %362, label %B892.endif, label %vec.epilog.iter.check210

vec.epilog.iter.check210:                         ; preds = %middle.block206
  %363 = and i64 %.55, 12
  %364 = icmp eq i64 %363, 0
  br i1 %364, label %B848.preheader, label %vec.epilog.ph212, !prof !10

vec.epilog.ph212:                                 ; preds = %vector.main.loop.iter.check195, %vec.epilog.iter.check210
  %vec.epilog.resume.val208 = phi i64 [ %n.vec198, %vec.epilog.iter.check210 ], [ 0, %vector.main.loop.iter.check195 ]
  br label %vec.epilog.vector.body215

vec.epilog.vector.body215:                        ; preds = %vec.epilog.vector.body215, %vec.epilog.ph212
  %index216 = phi i64 [ %vec.epilog.resume.val208, %vec.epilog.ph212 ], [ %index.next218, %vec.epilog.vector.body215 ]
  %365 = shl i64 %index216, 3
  %scevgep308 = getelementptr i8, ptr %lsr.iv376, i64 %365
  %wide.load217 = load <4 x double>, ptr %scevgep308, align 8
  %366 = shl i64 %index216, 3
  %scevgep305 = getelementptr i8, ptr %arg.scratch, i64 %366
  store <4 x double> %wide.load217, ptr %scevgep305, align 8
  %index.next218 = add nuw i64 %index216, 4
  %367 = icmp eq i64 %n.vec214, %index.next218
  br i1 %367, label %vec.epilog.middle.block219, label %vec.epilog.vector.body215, !llvm.loop !16

vec.epilog.middle.block219:                       ; preds = %vec.epilog.vector.body215
  %368 = icmp eq i64 %.55, %n.vec214
  br i1 %368, label %B892.endif, label %B848.preheader

B848.preheader:                                   ; preds = %iter.check193, %vec.epilog.iter.check210, %vec.epilog.middle.block219
  %.687848850.ph = phi i64 [ 0, %iter.check193 ], [ %n.vec198, %vec.epilog.iter.check210 ], [ %n.vec214, %vec.epilog.middle.block219 ]
  %369 = sub nsw i64 %.55, %.687848850.ph
  %xtraiter = and i64 %369, 7
  %lcmp.mod.not = icmp eq i64 %xtraiter, 0
  br i1 %lcmp.mod.not, label %B848.prol.loopexit, label %B848.prol.preheader

B848.prol.preheader:                              ; preds = %B848.preheader
  br label %B848.prol

B848.prol:                                        ; preds = %B848.prol.preheader, %B848.prol
  %lsr.iv313 = phi i64 [ %xtraiter, %B848.prol.preheader ], [ %lsr.iv.next, %B848.prol ]
  %.687848850.prol = phi i64 [ %.694.prol, %B848.prol ], [ %.687848850.ph, %B848.prol.preheader ]
  %.694.prol = add nuw i64 %.687848850.prol, 1
  %370 = shl i64 %.687848850.prol, 3
  %scevgep312 = getelementptr i8, ptr %lsr.iv376, i64 %370
  %.725.prol = load double, ptr %scevgep312, align 8
  %371 = shl i64 %.687848850.prol, 3
  %scevgep309 = getelementptr i8, ptr %arg.scratch, i64 %371
  store double %.725.prol, ptr %scevgep309, align 8
  %lsr.iv.next = add nsw i64 %lsr.iv313, -1
  %prol.iter.cmp.not = icmp eq i64 %lsr.iv.next, 0
  br i1 %prol.iter.cmp.not, label %B848.prol.loopexit, label %B848.prol, !llvm.loop !17

B848.prol.loopexit:                               ; preds = %B848.prol, %B848.preheader
  %.687848850.unr = phi i64 [ %.687848850.ph, %B848.preheader ], [ %.694.prol, %B848.prol ]
  %372 = sub nsw i64 %.687848850.ph, %.55
  %373 = icmp ugt i64 %372, -8
  br i1 %373, label %B892.endif, label %B848.preheader288

B848.preheader288:                                ; preds = %B848.prol.loopexit
  br label %B848

B892.endif:                                       ; preds = %B848, %B848.prol.loopexit, %middle.block206, %vec.epilog.middle.block219, %B508.endif
  %374 = icmp sgt i64 %.57, -2
  br i1 %374, label %iter.check155, label %B980.endif

iter.check155:                                    ; preds = %B892.endif
  %375 = icmp ult i64 %16, 4
  %diff.check151 = icmp ult i64 %352, 128
  %or.cond223 = select i1 %375, i1 true, i1 %diff.check151
  br i1 %or.cond223, label %B930.preheader, label %vector.main.loop.iter.check157

vector.main.loop.iter.check157:                   ; preds = %iter.check155
  %376 = icmp ult i64 %16, 16
  br i1 %376, label %vec.epilog.ph174, label %vector.body161.preheader

vector.body161.preheader:                         ; preds = %vector.main.loop.iter.check157
  br label %vector.body161

vector.body161:                                   ; preds = %vector.body161.preheader, %vector.body161
  %index162 = phi i64 [ %index.next167, %vector.body161 ], [ 0, %vector.body161.preheader ]
  %377 = shl i64 %index162, 3
  %scevgep364 = getelementptr i8, ptr %lsr.iv357, i64 %377
  %scevgep365 = getelementptr i8, ptr %scevgep364, i64 -96
  %378 = shl i64 %index162, 3
  %scevgep362 = getelementptr i8, ptr %lsr.iv357, i64 %378
  %scevgep363 = getelementptr i8, ptr %scevgep362, i64 -64
  %379 = shl i64 %index162, 3
  %scevgep360 = getelementptr i8, ptr %lsr.iv357, i64 %379
  %scevgep361 = getelementptr i8, ptr %scevgep360, i64 -32
  %380 = shl i64 %index162, 3
  %scevgep359 = getelementptr i8, ptr %lsr.iv357, i64 %380
  %wide.load163 = load <4 x double>, ptr %scevgep365, align 8
  %wide.load164 = load <4 x double>, ptr %scevgep363, align 8
  %wide.load165 = load <4 x double>, ptr %scevgep361, align 8
  %wide.load166 = load <4 x double>, ptr %scevgep359, align 8
  %381 = shl i64 %index162, 3
  %scevgep354 = getelementptr i8, ptr %scevgep348, i64 %381
  %scevgep355 = getelementptr i8, ptr %scevgep354, i64 -96
  %382 = shl i64 %index162, 3
  %scevgep352 = getelementptr i8, ptr %scevgep348, i64 %382
  %scevgep353 = getelementptr i8, ptr %scevgep352, i64 -64
  %383 = shl i64 %index162, 3
  %scevgep350 = getelementptr i8, ptr %scevgep348, i64 %383
  %scevgep351 = getelementptr i8, ptr %scevgep350, i64 -32
  %384 = shl i64 %index162, 3
  %scevgep349 = getelementptr i8, ptr %scevgep348, i64 %384
  store <4 x double> %wide.load163, ptr %scevgep355, align 8
  store <4 x double> %wide.load164, ptr %scevgep353, align 8
  store <4 x double> %wide.load165, ptr %scevgep351, align 8
  store <4 x double> %wide.load166, ptr %scevgep349, align 8
  %index.next167 = add nuw i64 %index162, 16
  %385 = icmp eq i64 %n.vec160, %index.next167
  br i1 %385, label %middle.block168, label %vector.body161, !llvm.loop !18

middle.block168:                                  ; preds = %vector.body161
  %386 = icmp eq i64 %16, %n.vec160
  br i1 %386, label %B980.endif, label %vec.epilog.iter.check172

vec.epilog.iter.check172:                         ; preds = %middle.block168
  %387 = and i64 %16, 12
  %388 = icmp eq i64 %387, 0
  br i1 %388, label %B930.preheader, label %vec.epilog.ph174, !prof !10

vec.epilog.ph174:                                 ; preds = %vector.main.loop.iter.check157, %vec.epilog.iter.check172
  %vec.epilog.resume.val170 = phi i64 [ %n.vec160, %vec.epilog.iter.check172 ], [ 0, %vector.main.loop.iter.check157 ]
  br label %vec.epilog.vector.body177

vec.epilog.vector.body177:                        ; preds = %vec.epilog.vector.body177, %vec.epilog.ph174
  %index178 = phi i64 [ %vec.epilog.resume.val170, %vec.epilog.ph174 ], [ %index.next180, %vec.epilog.vector.body177 ]
  %389 = shl i64 %index178, 3
  %scevgep369 = getelementptr i8, ptr %lsr.iv367, i64 %389
  %wide.load179 = load <4 x double>, ptr %scevgep369, align 8
  %390 = shl i64 %index178, 3
  %scevgep366 = getelementptr i8, ptr %1, i64 %390
  store <4 x double> %wide.load179, ptr %scevgep366, align 8
  %index.next180 = add nuw i64 %index178, 4
  %391 = icmp eq i64 %n.vec176, %index.next180
  br i1 %391, label %vec.epilog.middle.block181, label %vec.epilog.vector.body177, !llvm.loop !19

vec.epilog.middle.block181:                       ; preds = %vec.epilog.vector.body177
  %392 = icmp eq i64 %16, %n.vec176
  br i1 %392, label %B980.endif, label %B930.preheader

B930.preheader:                                   ; preds = %iter.check155, %vec.epilog.iter.check172, %vec.epilog.middle.block181
  %.816853857.ph = phi i64 [ %storemerge823, %iter.check155 ], [ %ind.end185, %vec.epilog.iter.check172 ], [ %20, %vec.epilog.middle.block181 ]
  %.823854856.ph = phi i64 [ 0, %iter.check155 ], [ %n.vec160, %vec.epilog.iter.check172 ], [ %n.vec176, %vec.epilog.middle.block181 ]
  %393 = add i64 %.816853857.ph, 1
  %394 = shl i64 %.823854856.ph, 3
  %395 = add i64 %27, %394
  br label %B930

B980.endif:                                       ; preds = %B930, %middle.block168, %vec.epilog.middle.block181, %B892.endif
  %.9851091.not = icmp slt i64 %.554, 1
  br i1 %.9851091.not, label %B4538, label %B1038.lr.ph

B1038.lr.ph:                                      ; preds = %B980.endif
  %.1239 = uitofp nneg i64 %.569 to double
  %.3275 = add i64 %.583, -1
  %.3276 = add i64 %.3275, %.597
  br label %B1038

B1052.endif.endif:                                ; preds = %B1038
  %.1051 = add nuw nsw i64 %sig_end.2.11121, 64
  %.13.i = tail call i64 @llvm.smin.i64(i64 %.1051, i64 %.554)
  %.1122 = sub i64 %.13.i, %sig_end.2.11121
  %.1171862.not = icmp slt i64 %.1122, 1
  br i1 %.1171862.not, label %B1330, label %B1138.lr.ph

B1138.lr.ph:                                      ; preds = %B1052.endif.endif
  %.neg = add i64 %sig_end.2.11121, 1
  %xtraiter237 = and i64 %.1122, 1
  %lcmp.mod238.not = icmp eq i64 %xtraiter237, 0
  br i1 %lcmp.mod238.not, label %B1138.prol.loopexit, label %B1138.prol

B1138.prol:                                       ; preds = %B1138.lr.ph
  %396 = icmp sgt i64 %.569, 1
  %.1180.prol = add nsw i64 %.1122, -1
  %.1184.prol = add nuw i64 %sig_end.2.11121, 1
  %.1233.prol = icmp slt i64 %sig_end.2.11121, %.569
  %or.cond.prol = and i1 %396, %.1233.prol
  %.1236.prol = sitofp i64 %sig_end.2.11121 to double
  br i1 %or.cond.prol, label %B1168.prol, label %B1252.prol

B1168.prol:                                       ; preds = %B1138.prol
  %.1237.prol = fmul double %.1236.prol, 0x400921FB54442D18
  %.1243.prol = fdiv double %.1237.prol, %.1239
  %.1244.prol = tail call double @llvm.cos.f64(double %.1243.prol)
  %.1245.prol = fsub double 1.000000e+00, %.1244.prol
  %.1246.prol = fmul double %.1245.prol, 5.000000e-01
  br label %B1252.prol

B1252.prol:                                       ; preds = %B1168.prol, %B1138.prol
  %env.2.4.prol = phi double [ %.1246.prol, %B1168.prol ], [ 1.000000e+00, %B1138.prol ]
  %.1254.prol = fmul double %.530, %env.2.4.prol
  %.1260.prol = fmul double %.539, %.1236.prol
  %.1261.prol = tail call double @llvm.sin.f64(double %.1260.prol)
  %.1262.prol = fmul double %.1261.prol, %.1254.prol
  %sunkaddr713 = mul i64 %.339, 8
  %sunkaddr714 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr713
  store double %.1262.prol, ptr %sunkaddr714, align 8
  br label %B1138.prol.loopexit

B1138.prol.loopexit:                              ; preds = %B1252.prol, %B1138.lr.ph
  %.1170860864.unr = phi i64 [ %.1122, %B1138.lr.ph ], [ %.1180.prol, %B1252.prol ]
  %.1177861863.unr = phi i64 [ %sig_end.2.11121, %B1138.lr.ph ], [ %.1184.prol, %B1252.prol ]
  %397 = icmp eq i64 %.554, %.neg
  br i1 %397, label %B1330, label %B1138.preheader

B1138.preheader:                                  ; preds = %B1138.prol.loopexit
  %398 = add i64 %.1170860864.unr, 2
  %399 = shl i64 %.1177861863.unr, 3
  %400 = shl i64 %sig_end.2.11121, 3
  %401 = sub i64 %399, %400
  %scevgep382 = getelementptr i8, ptr %scevgep381, i64 %401
  br label %B1138

B1474.endif:                                      ; preds = %B1330
  %.1329.le = tail call double @llvm.rint.f64(double %.1446)
  %.1338 = fcmp ogt double %.1329.le, 1.000000e+00
  %"$phi1454.2.2.2" = select i1 %.1338, double %.1329.le, double 1.000000e+00
  %.1360 = fcmp olt double %"$phi1454.2.2.2", %.124
  %"$phi1474.2.2.2" = select i1 %.1360, double %"$phi1454.2.2.2", double %.124
  %.5.i = fptosi double %"$phi1474.2.2.2" to i64
  %.1411 = getelementptr double, ptr %arg.log_table, i64 %.5.i
  %.1412 = load double, ptr %.1411, align 8
  %.1416 = fcmp oeq double %.1412, 0.000000e+00
  br i1 %.1416, label %B1534, label %B1664

B1820.endif:                                      ; preds = %B1796, %B1664
  %"$phi1820.2.2.2" = phi double [ %.1574, %B1796 ], [ %"$phi1756.2.2.2", %B1664 ]
  %402 = icmp slt i64 %.312, 1
  %sunkaddr715 = mul i64 %.263, 8
  %sunkaddr716 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr715
  %sunkaddr717 = getelementptr i8, ptr %sunkaddr716, i64 8
  %.1592 = load double, ptr %sunkaddr717, align 8
  %sunkaddr718 = mul i64 %.55, 8
  %sunkaddr719 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr718
  store double %"$phi1820.2.2.2", ptr %sunkaddr719, align 8
  %sunkaddr720 = mul i64 %.55, 8
  %sunkaddr721 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr720
  %sunkaddr722 = getelementptr i8, ptr %sunkaddr721, i64 8
  store double %.1592, ptr %sunkaddr722, align 8
  br i1 %402, label %B2480.endif, label %B1926.endif.preheader

B1926.endif.preheader:                            ; preds = %B1820.endif
  br label %B1926.endif

B1926.endif:                                      ; preds = %B1926.endif.preheader, %B2306
  %lsr.iv394 = phi ptr [ %arg.mech, %B1926.endif.preheader ], [ %scevgep395, %B2306 ]
  %.1685891899 = phi i64 [ %.1695, %B2306 ], [ %storemerge827, %B1926.endif.preheader ]
  %.1692892898 = phi i64 [ %.1699, %B2306 ], [ 0, %B1926.endif.preheader ]
  %403 = icmp sgt i64 %..320, 0
  %.1695 = add nsw i64 %.1685891899, -1
  %.1699 = add nuw nsw i64 %.1692892898, 8
  br i1 %403, label %B1998.preheader, label %B2306

B1998.preheader:                                  ; preds = %B1926.endif
  %404 = icmp ult i64 %..320, 4
  br i1 %404, label %B1998.epil.preheader, label %B1998.preheader282

B1998.preheader282:                               ; preds = %B1998.preheader
  br label %B1998

B2480.endif:                                      ; preds = %B2306, %B1820.endif
  %405 = icmp ult i64 %2, %const_mat628
  br i1 %405, label %iter.check108, label %B2566.endif

iter.check108:                                    ; preds = %B2480.endif
  %406 = icmp ult i64 %storemerge828, 4
  br i1 %406, label %B2522.preheader, label %vector.main.loop.iter.check110

vector.main.loop.iter.check110:                   ; preds = %iter.check108
  %407 = icmp ult i64 %storemerge828, 16
  br i1 %407, label %vec.epilog.ph134, label %vector.body114.preheader

vector.body114.preheader:                         ; preds = %vector.main.loop.iter.check110
  br label %vector.body114

vector.body114:                                   ; preds = %vector.body114.preheader, %vector.body114
  %lsr.iv415 = phi i64 [ 0, %vector.body114.preheader ], [ %lsr.iv.next416, %vector.body114 ]
  %408 = shl i64 %lsr.iv415, 3
  %scevgep431 = getelementptr i8, ptr %scevgep417, i64 %408
  %scevgep432 = getelementptr i8, ptr %scevgep431, i64 -8
  %409 = shl i64 %lsr.iv415, 3
  %scevgep429 = getelementptr i8, ptr %scevgep417, i64 %409
  %scevgep430 = getelementptr i8, ptr %scevgep429, i64 -40
  %410 = shl i64 %lsr.iv415, 3
  %scevgep427 = getelementptr i8, ptr %scevgep417, i64 %410
  %scevgep428 = getelementptr i8, ptr %scevgep427, i64 -72
  %411 = shl i64 %lsr.iv415, 3
  %scevgep425 = getelementptr i8, ptr %scevgep417, i64 %411
  %scevgep426 = getelementptr i8, ptr %scevgep425, i64 -104
  %wide.load116 = load <4 x double>, ptr %scevgep432, align 8
  %wide.load117 = load <4 x double>, ptr %scevgep430, align 8
  %wide.load118 = load <4 x double>, ptr %scevgep428, align 8
  %wide.load119 = load <4 x double>, ptr %scevgep426, align 8
  %412 = shl i64 %lsr.iv415, 3
  %scevgep424 = getelementptr i8, ptr %scevgep417, i64 %412
  %413 = shl i64 %lsr.iv415, 3
  %scevgep422 = getelementptr i8, ptr %scevgep417, i64 %413
  %scevgep423 = getelementptr i8, ptr %scevgep422, i64 -32
  %414 = shl i64 %lsr.iv415, 3
  %scevgep420 = getelementptr i8, ptr %scevgep417, i64 %414
  %scevgep421 = getelementptr i8, ptr %scevgep420, i64 -64
  %415 = shl i64 %lsr.iv415, 3
  %scevgep418 = getelementptr i8, ptr %scevgep417, i64 %415
  %scevgep419 = getelementptr i8, ptr %scevgep418, i64 -96
  store <4 x double> %wide.load116, ptr %scevgep424, align 8
  store <4 x double> %wide.load117, ptr %scevgep423, align 8
  store <4 x double> %wide.load118, ptr %scevgep421, align 8
  store <4 x double> %wide.load119, ptr %scevgep419, align 8
  %lsr.iv.next416 = add i64 %lsr.iv415, -16
  %416 = icmp eq i64 %44, %lsr.iv.next416
  br i1 %416, label %middle.block128, label %vector.body114, !llvm.loop !20

middle.block128:                                  ; preds = %vector.body114
  %417 = icmp eq i64 %storemerge828, %n.vec113
  br i1 %417, label %B2566.endif, label %vec.epilog.iter.check132

vec.epilog.iter.check132:                         ; preds = %middle.block128
  %418 = and i64 %storemerge828, 12
  %419 = icmp eq i64 %418, 0
  br i1 %419, label %B2522.preheader, label %vec.epilog.ph134, !prof !10

vec.epilog.ph134:                                 ; preds = %vector.main.loop.iter.check110, %vec.epilog.iter.check132
  %vec.epilog.resume.val130 = phi i64 [ %n.vec113, %vec.epilog.iter.check132 ], [ 0, %vector.main.loop.iter.check110 ]
  %420 = mul i64 %vec.epilog.resume.val130, -1
  br label %vec.epilog.vector.body137

vec.epilog.vector.body137:                        ; preds = %vec.epilog.vector.body137, %vec.epilog.ph134
  %lsr.iv433 = phi i64 [ %lsr.iv.next434, %vec.epilog.vector.body137 ], [ %420, %vec.epilog.ph134 ]
  %421 = shl i64 %lsr.iv433, 3
  %scevgep437 = getelementptr i8, ptr %scevgep435, i64 %421
  %scevgep438 = getelementptr i8, ptr %scevgep437, i64 -8
  %wide.load139 = load <4 x double>, ptr %scevgep438, align 8
  %422 = shl i64 %lsr.iv433, 3
  %scevgep436 = getelementptr i8, ptr %scevgep435, i64 %422
  store <4 x double> %wide.load139, ptr %scevgep436, align 8
  %lsr.iv.next434 = add i64 %lsr.iv433, -4
  %423 = icmp eq i64 %48, %lsr.iv.next434
  br i1 %423, label %vec.epilog.middle.block143, label %vec.epilog.vector.body137, !llvm.loop !21

vec.epilog.middle.block143:                       ; preds = %vec.epilog.vector.body137
  %424 = icmp eq i64 %storemerge828, %n.vec136
  br i1 %424, label %B2566.endif, label %B2522.preheader

B2522.preheader:                                  ; preds = %iter.check108, %vec.epilog.iter.check132, %vec.epilog.middle.block143
  %.2121904908.ph = phi i64 [ %storemerge828, %iter.check108 ], [ %ind.end, %vec.epilog.iter.check132 ], [ %23, %vec.epilog.middle.block143 ]
  %.2128905907.ph = phi i64 [ %.2042, %iter.check108 ], [ %ind.end147, %vec.epilog.iter.check132 ], [ %24, %vec.epilog.middle.block143 ]
  %425 = add nuw nsw i64 %.2121904908.ph, 1
  %426 = shl i64 %.2128905907.ph, 3
  %scevgep442 = getelementptr i8, ptr %scevgep441, i64 %426
  br label %B2522

B2566.endif:                                      ; preds = %B2522, %middle.block128, %vec.epilog.middle.block143, %B2480.endif
  %427 = icmp slt i64 %.55, 1
  br i1 %427, label %B2636.endif, label %iter.check76

iter.check76:                                     ; preds = %B2566.endif
  br i1 %or.cond224, label %B2598.preheader, label %vector.main.loop.iter.check78

vector.main.loop.iter.check78:                    ; preds = %iter.check76
  %428 = icmp ult i64 %.55, 16
  br i1 %428, label %vec.epilog.ph95, label %vector.body82.preheader

vector.body82.preheader:                          ; preds = %vector.main.loop.iter.check78
  br label %vector.body82

vector.body82:                                    ; preds = %vector.body82.preheader, %vector.body82
  %index83 = phi i64 [ %index.next88, %vector.body82 ], [ 0, %vector.body82.preheader ]
  %429 = shl i64 %index83, 3
  %scevgep460 = getelementptr i8, ptr %scevgep454, i64 %429
  %scevgep461 = getelementptr i8, ptr %scevgep460, i64 -96
  %430 = shl i64 %index83, 3
  %scevgep458 = getelementptr i8, ptr %scevgep454, i64 %430
  %scevgep459 = getelementptr i8, ptr %scevgep458, i64 -64
  %431 = shl i64 %index83, 3
  %scevgep456 = getelementptr i8, ptr %scevgep454, i64 %431
  %scevgep457 = getelementptr i8, ptr %scevgep456, i64 -32
  %432 = shl i64 %index83, 3
  %scevgep455 = getelementptr i8, ptr %scevgep454, i64 %432
  %wide.load84 = load <4 x double>, ptr %scevgep461, align 8
  %wide.load85 = load <4 x double>, ptr %scevgep459, align 8
  %wide.load86 = load <4 x double>, ptr %scevgep457, align 8
  %wide.load87 = load <4 x double>, ptr %scevgep455, align 8
  %sunkaddr723 = mul i64 %index83, 8
  %sunkaddr724 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr723
  store <4 x double> %wide.load84, ptr %sunkaddr724, align 8
  %sunkaddr725 = mul i64 %index83, 8
  %sunkaddr726 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr725
  %sunkaddr727 = getelementptr i8, ptr %sunkaddr726, i64 32
  store <4 x double> %wide.load85, ptr %sunkaddr727, align 8
  %sunkaddr728 = mul i64 %index83, 8
  %sunkaddr729 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr728
  %sunkaddr730 = getelementptr i8, ptr %sunkaddr729, i64 64
  store <4 x double> %wide.load86, ptr %sunkaddr730, align 8
  %sunkaddr731 = mul i64 %index83, 8
  %sunkaddr732 = getelementptr i8, ptr %arg.scratch, i64 %sunkaddr731
  %sunkaddr733 = getelementptr i8, ptr %sunkaddr732, i64 96
  store <4 x double> %wide.load87, ptr %sunkaddr733, align 8
  %index.next88 = add nuw i64 %index83, 16
  %433 = icmp eq i64 %n.vec198, %index.next88
  br i1 %433, label %middle.block89, label %vector.body82, !llvm.loop !22

middle.block89:                                   ; preds = %vector.body82
  %434 = icmp eq i64 %.55, %n.vec81
  br i1 %434, label %B2636.endif, label %vec.epilog.iter.check93

vec.epilog.iter.check93:                          ; preds = %middle.block89
  %435 = and i64 %.55, 12
  %436 = icmp eq i64 %435, 0
  br i1 %436, label %B2598.preheader, label %vec.epilog.ph95, !prof !10

vec.epilog.ph95:                                  ; preds = %vector.main.loop.iter.check78, %vec.epilog.iter.check93
  %vec.epilog.resume.val91 = phi i64 [ %n.vec81, %vec.epilog.iter.check93 ], [ 0, %vector.main.loop.iter.check78 ]
  %437 = add i64 %54, %vec.epilog.resume.val91
  %438 = shl i64 %vec.epilog.resume.val91, 3
  %scevgep464 = getelementptr i8, ptr %arg.scratch, i64 %438
  br label %vec.epilog.vector.body98

vec.epilog.vector.body98:                         ; preds = %vec.epilog.vector.body98, %vec.epilog.ph95
  %lsr.iv465 = phi ptr [ %scevgep466, %vec.epilog.vector.body98 ], [ %scevgep464, %vec.epilog.ph95 ]
  %lsr.iv462 = phi i64 [ %lsr.iv.next463, %vec.epilog.vector.body98 ], [ %437, %vec.epilog.ph95 ]
  %sunkaddr734 = getelementptr i8, ptr %lsr.iv465, i64 %31
  %sunkaddr735 = getelementptr i8, ptr %sunkaddr734, i64 32
  %wide.load100 = load <4 x double>, ptr %sunkaddr735, align 8
  store <4 x double> %wide.load100, ptr %lsr.iv465, align 8
  %lsr.iv.next463 = add i64 %lsr.iv462, 4
  %scevgep466 = getelementptr i8, ptr %lsr.iv465, i64 32
  %439 = icmp eq i64 %lsr.iv.next463, 0
  br i1 %439, label %vec.epilog.middle.block102, label %vec.epilog.vector.body98, !llvm.loop !23

vec.epilog.middle.block102:                       ; preds = %vec.epilog.vector.body98
  %440 = icmp eq i64 %.55, %n.vec97
  br i1 %440, label %B2636.endif, label %B2598.preheader

B2598.preheader:                                  ; preds = %iter.check76, %vec.epilog.iter.check93, %vec.epilog.middle.block102
  %.2262912914.ph = phi i64 [ 0, %iter.check76 ], [ %n.vec81, %vec.epilog.iter.check93 ], [ %n.vec97, %vec.epilog.middle.block102 ]
  %441 = sub nsw i64 %.55, %.2262912914.ph
  %xtraiter247 = and i64 %441, 7
  %lcmp.mod248.not = icmp eq i64 %xtraiter247, 0
  br i1 %lcmp.mod248.not, label %B2598.prol.loopexit, label %B2598.prol.preheader

B2598.prol.preheader:                             ; preds = %B2598.preheader
  %442 = shl i64 %.2262912914.ph, 3
  %scevgep468 = getelementptr i8, ptr %arg.scratch, i64 %442
  %443 = mul nsw i64 %xtraiter247, -1
  br label %B2598.prol

B2598.prol:                                       ; preds = %B2598.prol.preheader, %B2598.prol
  %lsr.iv472 = phi i64 [ 0, %B2598.prol.preheader ], [ %lsr.iv.next473, %B2598.prol ]
  %lsr.iv469 = phi ptr [ %scevgep468, %B2598.prol.preheader ], [ %scevgep470, %B2598.prol ]
  %sunkaddr736 = getelementptr i8, ptr %lsr.iv469, i64 %31
  %sunkaddr737 = getelementptr i8, ptr %sunkaddr736, i64 32
  %.2298.prol = load double, ptr %sunkaddr737, align 8
  store double %.2298.prol, ptr %lsr.iv469, align 8
  %scevgep470 = getelementptr i8, ptr %lsr.iv469, i64 8
  %lsr.iv.next473 = add nsw i64 %lsr.iv472, -1
  %prol.iter249.cmp.not = icmp eq i64 %443, %lsr.iv.next473
  br i1 %prol.iter249.cmp.not, label %B2598.prol.loopexit.loopexit, label %B2598.prol, !llvm.loop !24

B2598.prol.loopexit.loopexit:                     ; preds = %B2598.prol
  %444 = sub i64 %.2262912914.ph, %lsr.iv.next473
  br label %B2598.prol.loopexit

B2598.prol.loopexit:                              ; preds = %B2598.prol.loopexit.loopexit, %B2598.preheader
  %.2262912914.unr = phi i64 [ %.2262912914.ph, %B2598.preheader ], [ %444, %B2598.prol.loopexit.loopexit ]
  %445 = sub nsw i64 %.2262912914.ph, %.55
  %446 = icmp ugt i64 %445, -8
  br i1 %446, label %B2636.endif, label %B2598.preheader286

B2598.preheader286:                               ; preds = %B2598.prol.loopexit
  br label %B2598

B2636.endif:                                      ; preds = %B2598, %B2598.prol.loopexit, %middle.block89, %vec.epilog.middle.block102, %B2566.endif
  %447 = icmp slt i64 %.59, 1
  %.2311 = add nsw i64 %.9919711112, %.547
  %.2313 = getelementptr double, ptr %arg.dist, i64 %.2311
  %.2314 = load double, ptr %.2313, align 8
  br i1 %447, label %B2808, label %B2720.outer.preheader

B2720.outer.preheader:                            ; preds = %B2636.endif
  br label %B2720.outer

B2846.endif:                                      ; preds = %B2822
  %448 = icmp ult i64 %19, 3
  %sunkaddr738 = mul i64 %.2545, 8
  %sunkaddr739 = getelementptr inbounds i8, ptr %invariant.gep965, i64 %sunkaddr738
  %.2550 = load double, ptr %sunkaddr739, align 8
  %.2552 = fadd double %.2314, %.2550
  br i1 %448, label %B2862.epil.preheader, label %B2862.preheader

B2862.preheader:                                  ; preds = %B2846.endif
  br label %B2862

B3150.endif:                                      ; preds = %B2822
  %449 = icmp slt i64 %.61, 1
  br i1 %449, label %B3348, label %B3228.preheader

B3228.preheader:                                  ; preds = %B3088, %B3150.endif
  br i1 %or.cond225, label %B3228.preheader226, label %vector.ph

vector.ph:                                        ; preds = %B3228.preheader
  %broadcast.splatinsert = insertelement <4 x double> poison, double %.2314, i64 0
  %broadcast.splat = shufflevector <4 x double> %broadcast.splatinsert, <4 x double> poison, <4 x i32> zeroinitializer
  br label %vector.body

vector.body:                                      ; preds = %vector.body, %vector.ph
  %index = phi i64 [ 0, %vector.ph ], [ %index.next, %vector.body ]
  %450 = shl i64 %index, 3
  %scevgep540 = getelementptr i8, ptr %4, i64 %450
  %wide.load = load <4 x double>, ptr %scevgep540, align 8
  %451 = fadd <4 x double> %broadcast.splat, %wide.load
  %452 = tail call <4 x double> @llvm.exp.v4f64(<4 x double> %451)
  %453 = shl i64 %index, 3
  %scevgep539 = getelementptr i8, ptr %5, i64 %453
  store <4 x double> %452, ptr %scevgep539, align 8
  %index.next = add nuw i64 %index, 4
  %454 = icmp eq i64 %n.vec, %index.next
  br i1 %454, label %middle.block, label %vector.body, !llvm.loop !25

middle.block:                                     ; preds = %vector.body
  %455 = icmp eq i64 %.61, %n.vec
  br i1 %455, label %B3262.preheader, label %B3228.preheader226

B3228.preheader226:                               ; preds = %B3228.preheader, %middle.block
  %.3017946948.ph = phi i64 [ 0, %B3228.preheader ], [ %n.vec, %middle.block ]
  %456 = sub i64 %.61, %.3017946948.ph
  %xtraiter257 = and i64 %456, 7
  %lcmp.mod258.not = icmp eq i64 %xtraiter257, 0
  br i1 %lcmp.mod258.not, label %B3228.prol.loopexit, label %B3228.prol.preheader

B3228.prol.preheader:                             ; preds = %B3228.preheader226
  br label %B3228.prol

B3228.prol:                                       ; preds = %B3228.prol.preheader, %B3228.prol
  %lsr.iv543 = phi i64 [ %xtraiter257, %B3228.prol.preheader ], [ %lsr.iv.next544, %B3228.prol ]
  %.3017946948.prol = phi i64 [ %.3024.prol, %B3228.prol ], [ %.3017946948.ph, %B3228.prol.preheader ]
  %.3024.prol = add i64 %.3017946948.prol, 1
  %457 = shl i64 %.3017946948.prol, 3
  %scevgep542 = getelementptr i8, ptr %4, i64 %457
  %.3055.prol = load double, ptr %scevgep542, align 8
  %.3057.prol = fadd double %.2314, %.3055.prol
  %.3058.prol = tail call double @llvm.exp.f64(double %.3057.prol)
  %458 = shl i64 %.3017946948.prol, 3
  %scevgep541 = getelementptr i8, ptr %5, i64 %458
  store double %.3058.prol, ptr %scevgep541, align 8
  %lsr.iv.next544 = add nsw i64 %lsr.iv543, -1
  %prol.iter259.cmp.not = icmp eq i64 %lsr.iv.next544, 0
  br i1 %prol.iter259.cmp.not, label %B3228.prol.loopexit, label %B3228.prol, !llvm.loop !26

B3228.prol.loopexit:                              ; preds = %B3228.prol, %B3228.preheader226
  %.3017946948.unr = phi i64 [ %.3017946948.ph, %B3228.preheader226 ], [ %.3024.prol, %B3228.prol ]
  %459 = sub i64 %.3017946948.ph, %.61
  %460 = icmp ugt i64 %459, -8
  br i1 %460, label %B3262.preheader, label %B3228.preheader284

B3228.preheader284:                               ; preds = %B3228.prol.loopexit
  br label %B3228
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

define ptr @cfunc._ZN5stmid3sim6engine10_step_runsB2v1B66c8tJTIeFIjxB2IKSgI4CrvSCKg1MMbCQQPKkLTj8gMEITyVQXZgxD5MoghisCQA_3dE10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a(ptr readonly captures(none) %.1, ptr readonly captures(none) %.2, ptr readonly captures(none) %.3, ptr readonly captures(none) %.4, ptr readonly captures(none) %.5, ptr readonly captures(none) %.6, ptr readonly captures(none) %.7, ptr readonly captures(none) %.8, ptr readonly captures(none) %.9, ptr readonly captures(none) %.10, ptr readonly captures(none) %.11, ptr readonly captures(none) %.12, ptr readonly captures(none) %.13, ptr captures(none) %.14, ptr captures(none) %.15, ptr captures(none) %.16, ptr writeonly captures(none) %.17, ptr writeonly captures(none) %.18) local_unnamed_addr {
entry:
  %.20 = alloca ptr, align 8
  store ptr null, ptr %.20, align 8
  %.24 = call i32 @_ZN5stmid3sim6engine10_step_runsB2v1B66c8tJTIeFIjxB2IKSgI4CrvSCKg1MMbCQQPKkLTj8gMEITyVQXZgxD5MoghisCQA_3dE10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a10float64_2a8int64_2a10float64_2a(ptr nonnull %.20, ptr nonnull poison, ptr %.1, ptr %.2, ptr %.3, ptr %.4, ptr %.5, ptr %.6, ptr %.7, ptr %.8, ptr %.9, ptr %.10, ptr %.11, ptr %.12, ptr %.13, ptr %.14, ptr %.15, ptr %.16, ptr %.17, ptr %.18) #4
  %.34 = load ptr, ptr %.20, align 8
  %.36 = alloca i32, align 4
  store i32 0, ptr %.36, align 4
  %cond = icmp eq i32 %.24, 0
  br i1 %cond, label %common.ret, label %entry.if, !prof !27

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
!8 = distinct !{!8, !4}
!9 = distinct !{!9, !1, !6}
!10 = !{!"branch_weights", i32 4, i32 12}
!11 = distinct !{!11, !1, !6}
!12 = distinct !{!12, !6, !1}
!13 = distinct !{!13, !1}
!14 = distinct !{!14, !4}
!15 = distinct !{!15, !1, !6}
!16 = distinct !{!16, !1, !6}
!17 = distinct !{!17, !4}
!18 = distinct !{!18, !1, !6}
!19 = distinct !{!19, !1, !6}
!20 = distinct !{!20, !1, !6}
!21 = distinct !{!21, !1, !6}
!22 = distinct !{!22, !1, !6}
!23 = distinct !{!23, !1, !6}
!24 = distinct !{!24, !4}
!25 = distinct !{!25, !1, !6}
!26 = distinct !{!26, !4}
!27 = !{!"branch_weights", i32 49, i32 1}
