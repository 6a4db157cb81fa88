; stmid shipped IR {"made_by": {"llvmlite": "0.50.0", "numba": "0.68.1"}, "sources": {"tracker_engine.py": "08a52bf36f4ce0d4a6c7aed9e793b68adf5923e92f09094f2525c679a6454ef7"}, "symbol": "cfunc._ZN5stmid3lbh14tracker_engine6_trackB2v5B56c8tJTIeFIjxB2IKSgI4CrvQCk0Z4yRYcWsBAg6cJqBrMeIZJFEGM0QQAE10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a10float64_2a"}
; ModuleID = '_track'
source_filename = "<string>"
target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-i128:128-f80:128-n8:16:32:64-S128"
target triple = "x86_64-unknown-linux-gnu"

@_ZN08NumbaEnv5stmid3lbh14tracker_engine6_trackB2v5B56c8tJTIeFIjxB2IKSgI4CrvQCk0Z4yRYcWsBAg6cJqBrMeIZJFEGM0QQAE10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a10float64_2a = common local_unnamed_addr global ptr null

; Function Attrs: nofree norecurse nosync nounwind memory(argmem: readwrite)
define noundef i32 @_ZN5stmid3lbh14tracker_engine6_trackB2v5B56c8tJTIeFIjxB2IKSgI4CrvQCk0Z4yRYcWsBAg6cJqBrMeIZJFEGM0QQAE10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a10float64_2a(ptr noalias writeonly captures(none) %retptr, ptr noalias readnone captures(none) %excinfo, ptr readonly captures(none) %arg.prm, ptr readonly captures(none) %arg.dims, ptr readonly captures(none) %arg.x, ptr captures(none) %arg.state, ptr writeonly captures(none) %arg.v_out, ptr writeonly captures(none) %arg.amp_out) local_unnamed_addr #0 {
B0.endif:
  %.19 = load i64, ptr %arg.dims, align 8
  %.20 = getelementptr i8, ptr %arg.dims, i64 8
  %.21 = load i64, ptr %.20, align 8
  %.60 = load double, ptr %arg.prm, align 8
  %.61 = getelementptr i8, ptr %arg.prm, i64 8
  %.62 = load double, ptr %.61, align 8
  %.63 = getelementptr i8, ptr %arg.prm, i64 16
  %.64 = load double, ptr %.63, align 8
  %.65 = getelementptr i8, ptr %arg.prm, i64 24
  %.66 = load double, ptr %.65, align 8
  %.67 = getelementptr i8, ptr %arg.prm, i64 32
  %.68 = load double, ptr %.67, align 8
  %.69 = getelementptr i8, ptr %arg.prm, i64 40
  %.70 = load double, ptr %.69, align 8
  %.71 = getelementptr i8, ptr %arg.prm, i64 48
  %.72 = load double, ptr %.71, align 8
  %.138 = load double, ptr %arg.state, align 8
  %.140 = getelementptr i8, ptr %arg.state, i64 8
  %.141 = load double, ptr %.140, align 8
  %.143 = getelementptr i8, ptr %arg.state, i64 16
  %.144 = load double, ptr %.143, align 8
  %.146 = getelementptr i8, ptr %arg.state, i64 24
  %.147 = load double, ptr %.146, align 8
  %.26552.not = icmp slt i64 %.19, 1
  br i1 %.26552.not, label %B634, label %B294.lr.ph

B294.lr.ph:                                       ; preds = %B0.endif
  %.24 = getelementptr i8, ptr %arg.dims, i64 24
  %.25 = load i64, ptr %.24, align 8
  %.22 = getelementptr i8, ptr %arg.dims, i64 16
  %.23 = load i64, ptr %.22, align 8
  %.379.not = icmp eq i64 %.25, 0
  br i1 %.379.not, label %B294.lr.ph.split.us, label %B294.lr.ph.split

B294.lr.ph.split.us:                              ; preds = %B294.lr.ph
  %0 = icmp eq i64 %.23, 0
  br i1 %0, label %B634, label %B294.us.preheader

B294.us.preheader:                                ; preds = %B294.lr.ph.split.us
  %1 = icmp eq i64 %.19, 1
  br i1 %1, label %B294.us.epil.preheader, label %B294.us.preheader.new

B294.us.preheader.new:                            ; preds = %B294.us.preheader
  %const41 = bitcast i64 9223372036854775806 to i64
  %unroll_iter21 = and i64 %.19, %const41
  br label %B294.us

B294.us:                                          ; preds = %B294.us, %B294.us.preheader.new
  %z1.2.056.us = phi double [ %.141, %B294.us.preheader.new ], [ %.354.us.1, %B294.us ]
  %z0.2.055.us = phi double [ %.138, %B294.us.preheader.new ], [ %.344.us.1, %B294.us ]
  %.2715153.us = phi i64 [ 0, %B294.us.preheader.new ], [ %.278.us.1, %B294.us ]
  %sunkaddr = mul i64 %.2715153.us, 8
  %sunkaddr42 = getelementptr i8, ptr %arg.x, i64 %sunkaddr
  %.317.us = load double, ptr %sunkaddr42, align 8
  %.330.us = fmul double %.60, %.317.us
  %.332.us = fadd double %z0.2.055.us, %.330.us
  %.337.us = fmul double %.62, %.317.us
  %.339.us = fadd double %z1.2.056.us, %.337.us
  %.343.us = fmul double %.66, %.332.us
  %.344.us = fsub double %.339.us, %.343.us
  %.349.us = fmul double %.64, %.317.us
  %.353.us = fmul double %.68, %.332.us
  %.354.us = fsub double %.349.us, %.353.us
  %sunkaddr43 = mul i64 %.2715153.us, 8
  %sunkaddr44 = getelementptr i8, ptr %arg.v_out, i64 %sunkaddr43
  store double %.332.us, ptr %sunkaddr44, align 8
  %.278.us.1 = add nuw i64 %.2715153.us, 2
  %sunkaddr45 = mul i64 %.2715153.us, 8
  %sunkaddr46 = getelementptr i8, ptr %arg.x, i64 %sunkaddr45
  %sunkaddr47 = getelementptr i8, ptr %sunkaddr46, i64 8
  %.317.us.1 = load double, ptr %sunkaddr47, align 8
  %.330.us.1 = fmul double %.60, %.317.us.1
  %.332.us.1 = fadd double %.344.us, %.330.us.1
  %.337.us.1 = fmul double %.62, %.317.us.1
  %.339.us.1 = fadd double %.354.us, %.337.us.1
  %.343.us.1 = fmul double %.66, %.332.us.1
  %.344.us.1 = fsub double %.339.us.1, %.343.us.1
  %.349.us.1 = fmul double %.64, %.317.us.1
  %.353.us.1 = fmul double %.68, %.332.us.1
  %.354.us.1 = fsub double %.349.us.1, %.353.us.1
  %sunkaddr48 = mul i64 %.2715153.us, 8
  %sunkaddr49 = getelementptr i8, ptr %arg.v_out, i64 %sunkaddr48
  %sunkaddr50 = getelementptr i8, ptr %sunkaddr49, i64 8
  store double %.332.us.1, ptr %sunkaddr50, align 8
  %niter22.ncmp.1 = icmp eq i64 %unroll_iter21, %.278.us.1
  br i1 %niter22.ncmp.1, label %B634.loopexit.unr-lcssa, label %B294.us

B294.lr.ph.split:                                 ; preds = %B294.lr.ph
  %2 = icmp eq i64 %.23, 0
  br i1 %2, label %B294.us69.preheader, label %B294.preheader

B294.preheader:                                   ; preds = %B294.lr.ph.split
  br label %B294

B294.us69.preheader:                              ; preds = %B294.lr.ph.split
  %3 = icmp eq i64 %.19, 1
  br i1 %3, label %B294.us69.epil.preheader, label %B294.us69.preheader.new

B294.us69.preheader.new:                          ; preds = %B294.us69.preheader
  %const = bitcast i64 9223372036854775806 to i64
  %unroll_iter = and i64 %.19, %const
  %4 = add i64 %.21, 1
  br label %B294.us69

B294.us69:                                        ; preds = %B294.us69, %B294.us69.preheader.new
  %t2.2.058.us70 = phi double [ %.147, %B294.us69.preheader.new ], [ %.411.us.1, %B294.us69 ]
  %t1.2.057.us71 = phi double [ %.144, %B294.us69.preheader.new ], [ %.402.us.1, %B294.us69 ]
  %.2715153.us75 = phi i64 [ 0, %B294.us69.preheader.new ], [ %.278.us77.1, %B294.us69 ]
  %sunkaddr51 = mul i64 %.2715153.us75, 8
  %sunkaddr52 = getelementptr i8, ptr %arg.x, i64 %sunkaddr51
  %.317.us79 = load double, ptr %sunkaddr52, align 8
  %5 = add i64 %.21, %.2715153.us75
  %.385.us = sitofp i64 %5 to double
  %.386.us = fmul double %.72, %.385.us
  %.387.us = tail call double @llvm.sin.f64(double %.386.us)
  %.388.us = tail call double @llvm.cos.f64(double %.386.us)
  %.390.us = fmul double %t1.2.057.us71, %.387.us
  %.392.us = fmul double %t2.2.058.us70, %.388.us
  %.393.us = fadd double %.390.us, %.392.us
  %.395.us = fsub double %.317.us79, %.393.us
  %.399.us = fmul double %.70, %.395.us
  %.400.us = fmul double %.387.us, %.399.us
  %.402.us = fadd double %t1.2.057.us71, %.400.us
  %.409.us = fmul double %.388.us, %.399.us
  %.411.us = fadd double %t2.2.058.us70, %.409.us
  %.416.us = fmul double %.402.us, %.402.us
  %.417.us = fmul double %.411.us, %.411.us
  %.418.us = fadd double %.416.us, %.417.us
  %sqrt.us = tail call double @llvm.sqrt.f64(double %.418.us)
  %sunkaddr53 = mul i64 %.2715153.us75, 8
  %sunkaddr54 = getelementptr i8, ptr %arg.amp_out, i64 %sunkaddr53
  store double %sqrt.us, ptr %sunkaddr54, align 8
  %.278.us77.1 = add nuw i64 %.2715153.us75, 2
  %sunkaddr55 = mul i64 %.2715153.us75, 8
  %sunkaddr56 = getelementptr i8, ptr %arg.x, i64 %sunkaddr55
  %sunkaddr57 = getelementptr i8, ptr %sunkaddr56, i64 8
  %.317.us79.1 = load double, ptr %sunkaddr57, align 8
  %6 = add i64 %4, %.2715153.us75
  %.385.us.1 = sitofp i64 %6 to double
  %.386.us.1 = fmul double %.72, %.385.us.1
  %.387.us.1 = tail call double @llvm.sin.f64(double %.386.us.1)
  %.388.us.1 = tail call double @llvm.cos.f64(double %.386.us.1)
  %.390.us.1 = fmul double %.402.us, %.387.us.1
  %.392.us.1 = fmul double %.411.us, %.388.us.1
  %.393.us.1 = fadd double %.390.us.1, %.392.us.1
  %.395.us.1 = fsub double %.317.us79.1, %.393.us.1
  %.399.us.1 = fmul double %.70, %.395.us.1
  %.400.us.1 = fmul double %.387.us.1, %.399.us.1
  %.402.us.1 = fadd double %.402.us, %.400.us.1
  %.409.us.1 = fmul double %.388.us.1, %.399.us.1
  %.411.us.1 = fadd double %.411.us, %.409.us.1
  %.416.us.1 = fmul double %.402.us.1, %.402.us.1
  %.417.us.1 = fmul double %.411.us.1, %.411.us.1
  %.418.us.1 = fadd double %.416.us.1, %.417.us.1
  %sqrt.us.1 = tail call double @llvm.sqrt.f64(double %.418.us.1)
  %sunkaddr58 = mul i64 %.2715153.us75, 8
  %sunkaddr59 = getelementptr i8, ptr %arg.amp_out, i64 %sunkaddr58
  %sunkaddr60 = getelementptr i8, ptr %sunkaddr59, i64 8
  store double %sqrt.us.1, ptr %sunkaddr60, align 8
  %niter.ncmp.1 = icmp eq i64 %unroll_iter, %.278.us77.1
  br i1 %niter.ncmp.1, label %B634.loopexit11.unr-lcssa, label %B294.us69

B294:                                             ; preds = %B294.preheader, %B294
  %t2.2.058 = phi double [ %.411, %B294 ], [ %.147, %B294.preheader ]
  %t1.2.057 = phi double [ %.402, %B294 ], [ %.144, %B294.preheader ]
  %z1.2.056 = phi double [ %.354, %B294 ], [ %.141, %B294.preheader ]
  %z0.2.055 = phi double [ %.344, %B294 ], [ %.138, %B294.preheader ]
  %.2715153 = phi i64 [ %.278, %B294 ], [ 0, %B294.preheader ]
  %.278 = add nuw nsw i64 %.2715153, 1
  %7 = shl i64 %.2715153, 3
  %scevgep40 = getelementptr i8, ptr %arg.x, i64 %7
  %.317 = load double, ptr %scevgep40, align 8
  %.330 = fmul double %.60, %.317
  %.332 = fadd double %z0.2.055, %.330
  %.337 = fmul double %.62, %.317
  %.339 = fadd double %z1.2.056, %.337
  %.343 = fmul double %.66, %.332
  %.344 = fsub double %.339, %.343
  %.349 = fmul double %.64, %.317
  %.353 = fmul double %.68, %.332
  %.354 = fsub double %.349, %.353
  %8 = shl i64 %.2715153, 3
  %scevgep39 = getelementptr i8, ptr %arg.v_out, i64 %8
  store double %.332, ptr %scevgep39, align 8
  %9 = add i64 %.21, %.2715153
  %.385 = sitofp i64 %9 to double
  %.386 = fmul double %.72, %.385
  %.387 = tail call double @llvm.sin.f64(double %.386)
  %.388 = tail call double @llvm.cos.f64(double %.386)
  %.390 = fmul double %t1.2.057, %.387
  %.392 = fmul double %t2.2.058, %.388
  %.393 = fadd double %.390, %.392
  %.395 = fsub double %.332, %.393
  %.399 = fmul double %.70, %.395
  %.400 = fmul double %.387, %.399
  %.402 = fadd double %t1.2.057, %.400
  %.409 = fmul double %.388, %.399
  %.411 = fadd double %t2.2.058, %.409
  %.416 = fmul double %.402, %.402
  %.417 = fmul double %.411, %.411
  %.418 = fadd double %.416, %.417
  %sqrt = tail call double @llvm.sqrt.f64(double %.418)
  %10 = shl i64 %.2715153, 3
  %scevgep38 = getelementptr i8, ptr %arg.amp_out, i64 %10
  store double %sqrt, ptr %scevgep38, align 8
  %exitcond.not = icmp eq i64 %.19, %.278
  br i1 %exitcond.not, label %B634, label %B294

B634.loopexit.unr-lcssa:                          ; preds = %B294.us
  %11 = and i64 %.19, 1
  %lcmp.mod17.not = icmp eq i64 %11, 0
  br i1 %lcmp.mod17.not, label %B634, label %B294.us.epil.preheader

B294.us.epil.preheader:                           ; preds = %B634.loopexit.unr-lcssa, %B294.us.preheader
  %z1.2.056.us.epil.init = phi double [ %.141, %B294.us.preheader ], [ %.354.us.1, %B634.loopexit.unr-lcssa ]
  %z0.2.055.us.epil.init = phi double [ %.138, %B294.us.preheader ], [ %.344.us.1, %B634.loopexit.unr-lcssa ]
  %.2715153.us.epil.init = phi i64 [ 0, %B294.us.preheader ], [ %.278.us.1, %B634.loopexit.unr-lcssa ]
  %.316.us.epil = getelementptr double, ptr %arg.x, i64 %.2715153.us.epil.init
  %.317.us.epil = load double, ptr %.316.us.epil, align 8
  %.330.us.epil = fmul double %.60, %.317.us.epil
  %.332.us.epil = fadd double %z0.2.055.us.epil.init, %.330.us.epil
  %.337.us.epil = fmul double %.62, %.317.us.epil
  %.339.us.epil = fadd double %z1.2.056.us.epil.init, %.337.us.epil
  %.343.us.epil = fmul double %.66, %.332.us.epil
  %.344.us.epil = fsub double %.339.us.epil, %.343.us.epil
  %.349.us.epil = fmul double %.64, %.317.us.epil
  %.353.us.epil = fmul double %.68, %.332.us.epil
  %.354.us.epil = fsub double %.349.us.epil, %.353.us.epil
  %.361.us.epil = getelementptr double, ptr %arg.v_out, i64 %.2715153.us.epil.init
  store double %.332.us.epil, ptr %.361.us.epil, align 8
  br label %B634

B634.loopexit11.unr-lcssa:                        ; preds = %B294.us69
  %12 = and i64 %.19, 1
  %lcmp.mod.not = icmp eq i64 %12, 0
  br i1 %lcmp.mod.not, label %B634, label %B294.us69.epil.preheader

B294.us69.epil.preheader:                         ; preds = %B634.loopexit11.unr-lcssa, %B294.us69.preheader
  %t2.2.058.us70.epil.init = phi double [ %.147, %B294.us69.preheader ], [ %.411.us.1, %B634.loopexit11.unr-lcssa ]
  %t1.2.057.us71.epil.init = phi double [ %.144, %B294.us69.preheader ], [ %.402.us.1, %B634.loopexit11.unr-lcssa ]
  %.2715153.us75.epil.init = phi i64 [ 0, %B294.us69.preheader ], [ %.278.us77.1, %B634.loopexit11.unr-lcssa ]
  %.316.us78.epil = getelementptr double, ptr %arg.x, i64 %.2715153.us75.epil.init
  %.317.us79.epil = load double, ptr %.316.us78.epil, align 8
  %.383.us.epil = add nsw i64 %.2715153.us75.epil.init, %.21
  %.385.us.epil = sitofp i64 %.383.us.epil to double
  %.386.us.epil = fmul double %.72, %.385.us.epil
  %.387.us.epil = tail call double @llvm.sin.f64(double %.386.us.epil)
  %.388.us.epil = tail call double @llvm.cos.f64(double %.386.us.epil)
  %.390.us.epil = fmul double %t1.2.057.us71.epil.init, %.387.us.epil
  %.392.us.epil = fmul double %t2.2.058.us70.epil.init, %.388.us.epil
  %.393.us.epil = fadd double %.390.us.epil, %.392.us.epil
  %.395.us.epil = fsub double %.317.us79.epil, %.393.us.epil
  %.399.us.epil = fmul double %.70, %.395.us.epil
  %.400.us.epil = fmul double %.387.us.epil, %.399.us.epil
  %.402.us.epil = fadd double %t1.2.057.us71.epil.init, %.400.us.epil
  %.409.us.epil = fmul double %.388.us.epil, %.399.us.epil
  %.411.us.epil = fadd double %t2.2.058.us70.epil.init, %.409.us.epil
  %.416.us.epil = fmul double %.402.us.epil, %.402.us.epil
  %.417.us.epil = fmul double %.411.us.epil, %.411.us.epil
  %.418.us.epil = fadd double %.416.us.epil, %.417.us.epil
  %sqrt.us.epil = tail call double @llvm.sqrt.f64(double %.418.us.epil)
  %.422.us.epil = getelementptr double, ptr %arg.amp_out, i64 %.2715153.us75.epil.init
  store double %sqrt.us.epil, ptr %.422.us.epil, align 8
  br label %B634

B634:                                             ; preds = %B294, %B294.us69.epil.preheader, %B634.loopexit11.unr-lcssa, %B294.us.epil.preheader, %B634.loopexit.unr-lcssa, %B294.lr.ph.split.us, %B0.endif
  %z0.2.0.lcssa = phi double [ %.138, %B0.endif ], [ %.138, %B294.us69.epil.preheader ], [ %.344.us.epil, %B294.us.epil.preheader ], [ %.138, %B294.lr.ph.split.us ], [ %.344.us.1, %B634.loopexit.unr-lcssa ], [ %.138, %B634.loopexit11.unr-lcssa ], [ %.344, %B294 ]
  %z1.2.0.lcssa = phi double [ %.141, %B0.endif ], [ %.141, %B294.us69.epil.preheader ], [ %.354.us.epil, %B294.us.epil.preheader ], [ %.141, %B294.lr.ph.split.us ], [ %.354.us.1, %B634.loopexit.unr-lcssa ], [ %.141, %B634.loopexit11.unr-lcssa ], [ %.354, %B294 ]
  %t1.2.0.lcssa = phi double [ %.144, %B0.endif ], [ %.402.us.epil, %B294.us69.epil.preheader ], [ %.144, %B294.us.epil.preheader ], [ %.144, %B294.lr.ph.split.us ], [ %.144, %B634.loopexit.unr-lcssa ], [ %.402.us.1, %B634.loopexit11.unr-lcssa ], [ %.402, %B294 ]
  %t2.2.0.lcssa = phi double [ %.147, %B0.endif ], [ %.411.us.epil, %B294.us69.epil.preheader ], [ %.147, %B294.us.epil.preheader ], [ %.147, %B294.lr.ph.split.us ], [ %.147, %B634.loopexit.unr-lcssa ], [ %.411.us.1, %B634.loopexit11.unr-lcssa ], [ %.411, %B294 ]
  store double %z0.2.0.lcssa, ptr %arg.state, align 8
  %sunkaddr61 = getelementptr i8, ptr %arg.state, i64 8
  store double %z1.2.0.lcssa, ptr %sunkaddr61, align 8
  %sunkaddr62 = getelementptr i8, ptr %arg.state, i64 16
  store double %t1.2.0.lcssa, ptr %sunkaddr62, align 8
  %sunkaddr63 = getelementptr i8, ptr %arg.state, i64 24
  store double %t2.2.0.lcssa, ptr %sunkaddr63, align 8
  store ptr null, ptr %retptr, align 8
  ret i32 0
}

; Function Attrs: mustprogress nocallback nocreateundeforpoison nofree nosync nounwind speculatable willreturn memory(none)
declare double @llvm.sin.f64(double) #1

; Function Attrs: mustprogress nocallback nocreateundeforpoison nofree nosync nounwind speculatable willreturn memory(none)
declare double @llvm.cos.f64(double) #1

; Function Attrs: mustprogress nocallback nocreateundeforpoison nofree nosync nounwind speculatable willreturn memory(none)
declare double @llvm.sqrt.f64(double) #1

; Function Attrs: nofree norecurse nosync nounwind memory(argmem: readwrite)
define ptr @cfunc._ZN5stmid3lbh14tracker_engine6_trackB2v5B56c8tJTIeFIjxB2IKSgI4CrvQCk0Z4yRYcWsBAg6cJqBrMeIZJFEGM0QQAE10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a10float64_2a(ptr readonly captures(none) %.1, ptr readonly captures(none) %.2, ptr readonly captures(none) %.3, ptr captures(none) %.4, ptr writeonly captures(none) %.5, ptr writeonly captures(none) %.6) local_unnamed_addr #0 {
entry:
  %.8 = alloca ptr, align 8
  store ptr null, ptr %.8, align 8
  %.12 = call i32 @_ZN5stmid3lbh14tracker_engine6_trackB2v5B56c8tJTIeFIjxB2IKSgI4CrvQCk0Z4yRYcWsBAg6cJqBrMeIZJFEGM0QQAE10float64_2a8int64_2a10float64_2a10float64_2a10float64_2a10float64_2a(ptr nonnull %.8, ptr nonnull poison, ptr %.1, ptr %.2, ptr %.3, ptr %.4, ptr %.5, ptr %.6) #3
  %.22 = load ptr, ptr %.8, align 8
  ret ptr %.22
}

; Function Attrs: nocallback nofree nosync nounwind willreturn memory(inaccessiblemem: write)
declare void @llvm.assume(i1 noundef) #2

attributes #0 = { nofree norecurse nosync nounwind memory(argmem: readwrite) }
attributes #1 = { mustprogress nocallback nocreateundeforpoison nofree nosync nounwind speculatable willreturn memory(none) }
attributes #2 = { nocallback nofree nosync nounwind willreturn memory(inaccessiblemem: write) }
attributes #3 = { noinline }
