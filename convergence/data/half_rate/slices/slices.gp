label_0 = "closed"; time_0 = 0.300240; q_0 = 0.139
label_1 = "unloading"; time_1 = 0.500400; q_1 = 0.691
label_2 = "opening"; time_2 = 0.560448; q_2 = 19.205
label_3 = "just open"; time_3 = 0.600480; q_3 = 250.079
label_4 = "peak flow"; time_4 = 0.640512; q_4 = 302.959
label_5 = "decelerating"; time_5 = 0.700560; q_5 = 295.342
label_6 = "closing"; time_6 = 0.770616; q_6 = -87.915
label_7 = "just closed"; time_7 = 0.790632; q_7 = 76.552
panels = 8; wmax = 292.172; half_width = 2.25; z_lo = -4; z_hi = 5
