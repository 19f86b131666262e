label_0 = "closed"; time_0 = 1.079568; q_0 = 0.078
annulus_z_0 = -0.009053; prolapse_0 = -0.10828
label_1 = "unloading"; time_1 = 1.289484; q_1 = 0.411
annulus_z_1 = -0.009002; prolapse_1 = -0.10876
label_2 = "opening"; time_2 = 1.359456; q_2 = 30.754
annulus_z_2 = -0.008982; prolapse_2 = -0.10973
label_3 = "just open"; time_3 = 1.409436; q_3 = 298.967
annulus_z_3 = -0.009764; prolapse_3 = -0.11063
label_4 = "peak flow"; time_4 = 1.469412; q_4 = 320.819
annulus_z_4 = -0.010569; prolapse_4 = -0.10764
label_5 = "decelerating"; time_5 = 1.519392; q_5 = 314.261
annulus_z_5 = -0.010944; prolapse_5 = -0.10619
label_6 = "closing"; time_6 = 1.579368; q_6 = -6.218
annulus_z_6 = -0.010649; prolapse_6 = -0.10447
label_7 = "end of beat"; time_7 = 1.599360; q_7 = -291.314
annulus_z_7 = -0.010203; prolapse_7 = -0.10578
panels = 8; wmax = 289.362; half_width = 2.25; z_lo = -4; z_hi = 5
