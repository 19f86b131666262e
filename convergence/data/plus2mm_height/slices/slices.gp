label_0 = "closed"; time_0 = 1.080864; q_0 = 0.089
label_1 = "unloading"; time_1 = 1.291032; q_1 = 0.320
label_2 = "opening"; time_2 = 1.361088; q_2 = 34.252
label_3 = "just open"; time_3 = 1.391112; q_3 = 295.685
label_4 = "peak flow"; time_4 = 1.421136; q_4 = 402.727
label_5 = "decelerating"; time_5 = 1.491192; q_5 = 371.352
label_6 = "closing"; time_6 = 1.571256; q_6 = -18.387
label_7 = "just closed"; time_7 = 1.591272; q_7 = 8.906
panels = 8; wmax = 386.642; half_width = 2.25; z_lo = -4; z_hi = 5
