/* design_figures.h -- what `ibvalve design` draws and writes for figures:
 * the PNG view of the loaded leaflets and the plain-column data of --data.
 * The gnuplot scripts are the .gp files of figures/program, compiled into
 * the program by tools/embed.sh (see the Makefile), so the program finds
 * them wherever it is installed. Both functions report their errors on
 * stderr and return 0 on success, 1 on failure. */
#ifndef IBV_PROG_DESIGN_FIGURES_H
#define IBV_PROG_DESIGN_FIGURES_H
#include "valve/valve.h"

/* Draw lf with figures/program/valve-view.gp into the PNG file png. */
int figures_plot_loaded(const ibv_leaflet *lf, const char *png, const char *heading);

/* Write loaded.dat, open.dat, vertex_maps.dat, constitutive_curves.dat and
 * figures.gp (figures/program/design-data.gp) into dir (created if needed). */
int figures_write_data(const char *dir, const ibv_valve *v);

/* The FSI box the set-up schematic is drawn in (from the scene's fsi group). */
typedef struct figures_box {
  double half_width;   /* L, cm */
  double z_lo;         /* bottom of the box, cm; the box is [-L, L]^2 x [z_lo, z_lo + 4L] */
  double straightener; /* thickness of the flow-straightener slab above z_lo, cm */
} figures_box;

/* The data of the paper's construction figures and table (make paper), into dir:
 * annulus.dat, leaflet0.dat, leaflet0_mesh8.dat, loaded_mesh8.dat,
 * setup.dat (with a structure) and numbers.tsv; see each file's header. */
int figures_write_paper(const char *dir, const ibv_valve *v, const figures_box *box);
#endif
