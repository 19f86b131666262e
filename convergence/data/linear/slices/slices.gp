label_0 = "closed"; time_0 = 1.070856; q_0 = -4.712
label_1 = "unloading"; time_1 = 1.271016; q_1 = -3.237
label_2 = "opening"; time_2 = 1.341072; q_2 = 13.785
label_3 = "just open"; time_3 = 1.401120; q_3 = 241.986
label_4 = "peak flow"; time_4 = 1.461168; q_4 = 259.039
label_5 = "decelerating"; time_5 = 1.511208; q_5 = 257.803
label_6 = "closing"; time_6 = 1.571256; q_6 = 6.923
label_7 = "just closed"; time_7 = 1.591272; q_7 = -182.725
panels = 8; wmax = 295.829; half_width = 2.25; z_lo = -4; z_hi = 5
