label_0 = "closed"; time_0 = 1.881504; q_0 = 0.083
label_1 = "unloading"; time_1 = 2.091672; q_1 = 0.350
label_2 = "opening"; time_2 = 2.161728; q_2 = 52.132
label_3 = "just open"; time_3 = 2.191752; q_3 = 352.360
label_4 = "peak flow"; time_4 = 2.231784; q_4 = 429.034
label_5 = "decelerating"; time_5 = 2.301840; q_5 = 396.667
label_6 = "closing"; time_6 = 2.371896; q_6 = -11.315
label_7 = "just closed"; time_7 = 2.391912; q_7 = 60.433
panels = 8; wmax = 474.108; half_width = 2.25; z_lo = -4; z_hi = 5
