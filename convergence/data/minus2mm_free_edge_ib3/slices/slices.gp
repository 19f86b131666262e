label_0 = "closed"; time_0 = 0.289884; q_0 = 0.164
annulus_z_0 = -0.008895; prolapse_0 = -0.08380
label_1 = "unloading"; time_1 = 0.499800; q_1 = 0.469
annulus_z_1 = -0.008959; prolapse_1 = -0.08496
label_2 = "opening"; time_2 = 0.569772; q_2 = 32.087
annulus_z_2 = -0.009459; prolapse_2 = -0.08945
label_3 = "just open"; time_3 = 0.589764; q_3 = 170.418
annulus_z_3 = -0.008699; prolapse_3 = -0.08945
label_4 = "peak flow"; time_4 = 0.619752; q_4 = 301.628
annulus_z_4 = -0.009204; prolapse_4 = -0.08919
label_5 = "decelerating"; time_5 = 0.689724; q_5 = 287.379
annulus_z_5 = -0.009777; prolapse_5 = -0.08915
label_6 = "closing"; time_6 = 0.769692; q_6 = -72.936
annulus_z_6 = -0.008926; prolapse_6 = -0.08786
label_7 = "just closed"; time_7 = 0.799680; q_7 = -14.682
annulus_z_7 = -0.009157; prolapse_7 = -0.08740
panels = 8; wmax = 269.383; half_width = 2.25; z_lo = -4; z_hi = 5
