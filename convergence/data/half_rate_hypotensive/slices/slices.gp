label_0 = "closed"; time_0 = 0.280224; q_0 = 0.154
label_1 = "unloading"; time_1 = 0.490392; q_1 = 0.585
label_2 = "opening"; time_2 = 0.560448; q_2 = 18.000
label_3 = "just open"; time_3 = 0.630504; q_3 = 236.161
label_4 = "peak flow"; time_4 = 0.710568; q_4 = 252.452
label_5 = "decelerating"; time_5 = 0.740592; q_5 = 227.284
label_6 = "closing"; time_6 = 0.780624; q_6 = -108.000
label_7 = "just closed"; time_7 = 0.790632; q_7 = -252.065
panels = 8; wmax = 189.878; half_width = 2.25; z_lo = -4; z_hi = 5
