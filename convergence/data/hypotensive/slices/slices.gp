label_0 = "closed"; time_0 = 1.871496; q_0 = 0.108
annulus_z_0 = -0.010977; prolapse_0 = -0.09786
label_1 = "unloading"; time_1 = 2.081664; q_1 = 0.608
annulus_z_1 = -0.010763; prolapse_1 = -0.09825
label_2 = "opening"; time_2 = 2.151720; q_2 = 26.018
annulus_z_2 = -0.010900; prolapse_2 = -0.09833
label_3 = "just open"; time_3 = 2.191752; q_3 = 288.517
annulus_z_3 = -0.011499; prolapse_3 = -0.09788
label_4 = "peak flow"; time_4 = 2.241792; q_4 = 354.513
annulus_z_4 = -0.012363; prolapse_4 = -0.09624
label_5 = "decelerating"; time_5 = 2.311848; q_5 = 342.725
annulus_z_5 = -0.012713; prolapse_5 = -0.09380
label_6 = "closing"; time_6 = 2.381904; q_6 = -22.548
annulus_z_6 = -0.012372; prolapse_6 = -0.09243
label_7 = "end of beat"; time_7 = 2.391912; q_7 = -178.870
annulus_z_7 = -0.012118; prolapse_7 = -0.09278
panels = 8; wmax = 227.424; half_width = 2.25; z_lo = -4; z_hi = 5
