label_0 = "closed"; time_0 = 0.289884; q_0 = 0.145
annulus_z_0 = -0.009818; prolapse_0 = -0.09420
label_1 = "unloading"; time_1 = 0.499800; q_1 = 0.455
annulus_z_1 = -0.009681; prolapse_1 = -0.09644
label_2 = "opening"; time_2 = 0.569772; q_2 = 30.900
annulus_z_2 = -0.009129; prolapse_2 = -0.10414
label_3 = "just open"; time_3 = 0.589764; q_3 = 169.703
annulus_z_3 = -0.009219; prolapse_3 = -0.10461
label_4 = "peak flow"; time_4 = 0.619752; q_4 = 297.164
annulus_z_4 = -0.009612; prolapse_4 = -0.10500
label_5 = "decelerating"; time_5 = 0.689724; q_5 = 285.756
annulus_z_5 = -0.009189; prolapse_5 = -0.10466
label_6 = "closing"; time_6 = 0.769692; q_6 = -66.704
annulus_z_6 = -0.009129; prolapse_6 = -0.10282
label_7 = "just closed"; time_7 = 0.799680; q_7 = 39.832
annulus_z_7 = -0.009218; prolapse_7 = -0.09868
panels = 8; wmax = 204.901; half_width = 2.25; z_lo = -4; z_hi = 5
