label_0 = "closed"; time_0 = 0.289884; q_0 = 0.024
annulus_z_0 = -0.008552; prolapse_0 = -0.10865
label_1 = "unloading"; time_1 = 0.499800; q_1 = 0.351
annulus_z_1 = -0.008659; prolapse_1 = -0.10931
label_2 = "opening"; time_2 = 0.569772; q_2 = 24.130
annulus_z_2 = -0.008557; prolapse_2 = -0.11032
label_3 = "just open"; time_3 = 0.619752; q_3 = 231.318
annulus_z_3 = -0.008799; prolapse_3 = -0.11194
label_4 = "peak flow"; time_4 = 0.669732; q_4 = 254.687
annulus_z_4 = -0.009535; prolapse_4 = -0.11034
label_5 = "decelerating"; time_5 = 0.729708; q_5 = 243.186
annulus_z_5 = -0.010056; prolapse_5 = -0.10944
label_6 = "closing"; time_6 = 0.779688; q_6 = -90.839
annulus_z_6 = -0.009498; prolapse_6 = -0.10803
label_7 = "just closed"; time_7 = 0.799680; q_7 = 6.190
annulus_z_7 = -0.009353; prolapse_7 = -0.10948
panels = 8; wmax = 343.136; half_width = 2.25; z_lo = -4; z_hi = 5
