label_0 = "closed"; time_0 = 1.879248; q_0 = 0.065
label_1 = "unloading"; time_1 = 2.089164; q_1 = 0.197
label_2 = "opening"; time_2 = 2.159136; q_2 = 34.831
label_3 = "just open"; time_3 = 2.189124; q_3 = 405.177
label_4 = "peak flow"; time_4 = 2.219112; q_4 = 499.809
label_5 = "decelerating"; time_5 = 2.289084; q_5 = 445.024
label_6 = "closing"; time_6 = 2.369052; q_6 = -111.793
label_7 = "just closed"; time_7 = 2.399040; q_7 = -33.539
panels = 8; wmax = 464.325; half_width = 2.25; z_lo = -4; z_hi = 5
