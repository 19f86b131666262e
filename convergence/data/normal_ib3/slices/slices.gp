label_0 = "closed"; time_0 = 1.079568; q_0 = 0.073
annulus_z_0 = -0.009278; prolapse_0 = -0.09663
label_1 = "unloading"; time_1 = 1.289484; q_1 = 0.275
annulus_z_1 = -0.009215; prolapse_1 = -0.09820
label_2 = "opening"; time_2 = 1.359456; q_2 = 28.933
annulus_z_2 = -0.009323; prolapse_2 = -0.10338
label_3 = "just open"; time_3 = 1.389444; q_3 = 312.363
annulus_z_3 = -0.009183; prolapse_3 = -0.10459
label_4 = "peak flow"; time_4 = 1.419432; q_4 = 389.123
annulus_z_4 = -0.009217; prolapse_4 = -0.10450
label_5 = "decelerating"; time_5 = 1.489404; q_5 = 360.585
annulus_z_5 = -0.008854; prolapse_5 = -0.10236
label_6 = "closing"; time_6 = 1.569372; q_6 = 14.392
annulus_z_6 = -0.008936; prolapse_6 = -0.10172
label_7 = "end of beat"; time_7 = 1.599360; q_7 = -53.934
annulus_z_7 = -0.008772; prolapse_7 = -0.09602
panels = 8; wmax = 285.074; half_width = 2.25; z_lo = -4; z_hi = 5
