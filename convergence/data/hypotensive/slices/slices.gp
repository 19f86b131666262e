label_0 = "closed"; time_0 = 1.871496; q_0 = 0.108
label_1 = "unloading"; time_1 = 2.081664; q_1 = 0.608
label_2 = "opening"; time_2 = 2.151720; q_2 = 26.018
label_3 = "just open"; time_3 = 2.191752; q_3 = 288.517
label_4 = "peak flow"; time_4 = 2.241792; q_4 = 354.513
label_5 = "decelerating"; time_5 = 2.311848; q_5 = 342.725
label_6 = "closing"; time_6 = 2.381904; q_6 = -22.548
label_7 = "just closed"; time_7 = 2.391912; q_7 = -178.870
panels = 8; wmax = 227.424; half_width = 2.25; z_lo = -4; z_hi = 5
