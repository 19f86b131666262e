label_0 = "closed"; time_0 = 0.290232; q_0 = 0.078
label_1 = "unloading"; time_1 = 0.500400; q_1 = 0.450
label_2 = "opening"; time_2 = 0.570456; q_2 = 30.856
label_3 = "just open"; time_3 = 0.610488; q_3 = 281.440
label_4 = "peak flow"; time_4 = 0.650520; q_4 = 301.329
label_5 = "decelerating"; time_5 = 0.710568; q_5 = 294.351
label_6 = "closing"; time_6 = 0.770616; q_6 = -87.015
label_7 = "just closed"; time_7 = 0.790632; q_7 = -97.939
panels = 8; wmax = 683.957; half_width = 2.25; z_lo = -4; z_hi = 5
