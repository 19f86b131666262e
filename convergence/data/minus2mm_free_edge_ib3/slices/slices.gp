label_0 = "closed"; time_0 = 1.089564; q_0 = -32.464
annulus_z_0 = -0.009423; prolapse_0 = -0.08719
label_1 = "unloading"; time_1 = 1.299480; q_1 = -53.669
annulus_z_1 = -0.009632; prolapse_1 = -0.08921
label_2 = "opening"; time_2 = 1.369452; q_2 = 112.227
annulus_z_2 = -0.009726; prolapse_2 = -0.08923
label_3 = "just open"; time_3 = 1.389444; q_3 = 352.632
annulus_z_3 = -0.009886; prolapse_3 = -0.08899
label_4 = "peak flow"; time_4 = 1.419432; q_4 = 420.630
annulus_z_4 = -0.010279; prolapse_4 = -0.08866
label_5 = "decelerating"; time_5 = 1.499400; q_5 = 374.966
annulus_z_5 = -0.010796; prolapse_5 = -0.08926
label_6 = "closing"; time_6 = 1.579368; q_6 = -142.719
annulus_z_6 = -0.009705; prolapse_6 = -0.08931
label_7 = "end of beat"; time_7 = 1.599360; q_7 = -129.126
annulus_z_7 = -0.009481; prolapse_7 = -0.08933
panels = 8; wmax = 491.052; half_width = 2.25; z_lo = -4; z_hi = 5
