label_0 = "closed"; time_0 = 0.290232; q_0 = 0.099
label_1 = "unloading"; time_1 = 0.500400; q_1 = 0.473
label_2 = "opening"; time_2 = 0.570456; q_2 = 31.153
label_3 = "just open"; time_3 = 0.610488; q_3 = 279.128
label_4 = "peak flow"; time_4 = 0.660528; q_4 = 301.579
label_5 = "decelerating"; time_5 = 0.710568; q_5 = 290.675
label_6 = "closing"; time_6 = 0.770616; q_6 = -87.060
label_7 = "just closed"; time_7 = 0.790632; q_7 = 58.692
panels = 8; wmax = 526.179; half_width = 2.25; z_lo = -4; z_hi = 5
