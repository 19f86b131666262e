label_0 = "closed"; time_0 = 0.279888; q_0 = 0.230
annulus_z_0 = -0.010661; prolapse_0 = -0.08550
label_1 = "unloading"; time_1 = 0.489804; q_1 = 0.366
annulus_z_1 = -0.010531; prolapse_1 = -0.08834
label_2 = "opening"; time_2 = 0.559776; q_2 = 18.450
annulus_z_2 = -0.010289; prolapse_2 = -0.09715
label_3 = "just open"; time_3 = 0.589764; q_3 = 168.837
annulus_z_3 = -0.010306; prolapse_3 = -0.09722
label_4 = "peak flow"; time_4 = 0.619752; q_4 = 301.903
annulus_z_4 = -0.010306; prolapse_4 = -0.09680
label_5 = "decelerating"; time_5 = 0.689724; q_5 = 290.026
annulus_z_5 = -0.010201; prolapse_5 = -0.09721
label_6 = "closing"; time_6 = 0.769692; q_6 = -69.279
annulus_z_6 = -0.010279; prolapse_6 = -0.09619
label_7 = "end of beat"; time_7 = 0.799680; q_7 = 47.141
annulus_z_7 = -0.010374; prolapse_7 = -0.08502
panels = 8; wmax = 203.217; half_width = 2.25; z_lo = -4; z_hi = 5
