# check_paraview_run.py -- open the PREFIX.xdmf of an `ibvalve run` scene in ParaView (pvbatch)
# the way a user does and check it against the run (make check-paraview; layout:
# src/cardio/frames.h, what a run shows: src/cardio/ibrun.h).
#
#   pvbatch tools/check_paraview_run.py PREFIX.xdmf TRACE.tsv RUN.log OUT.png
# TRACE.tsv is the run's PREFIX_trace.tsv, whose t column holds every frame's time (frames on
# trace rows); RUN.log its standard output, whose first line gives the structure's counts
# ("M markers, S springs, T triangles": the sphere's and cylinder's triangles). Checks, for every
# frame: ParaView's time steps are frame times of the trace, evenly spaced; the blocks markers,
# springs (and surface when TRIANGLES > 0) have M points, S and T cells and
# a 3-component displacement per point, zero at frame 0 and not at the last; every slice block
# has one 3-component velocity and one pressure per cell. Renders the last frame as a PNG.
import os, sys
from paraview.simple import XDMFReader, Show, Render, SaveScreenshot, GetActiveViewOrCreate, ColorBy
from paraview import servermanager as sm
from vtk.numpy_interface import dataset_adapter as dsa
import numpy as np

import re
xdmf, trace, log, png = sys.argv[1:5]
m = re.search(r'(\d+) markers, (\d+) springs, (\d+) triangles', open(log).read())
nm, nseg, ntri = (int(g) for g in m.groups())
tt = [float(l.split()[0]) for l in open(trace) if not l.startswith('#')]
fails = 0
def check(ok, what):
    global fails
    if not ok:
        fails += 1
        print('FAIL:', what)

r = XDMFReader(FileNames=[xdmf])
r.UpdatePipelineInformation()
tv = list(r.TimestepValues)
check(len(tv) >= 2, 'only %d time steps' % len(tv))
check(all(min(abs(t - s) for s in tt) < 1e-9 for t in tv), 'ParaView times %s are not trace times' % tv[:4])
gaps = np.diff(tv)
check(len(gaps) and np.allclose(gaps, gaps[0], rtol=1e-6), 'frames not evenly spaced: %s' % gaps[:4])
want = {'markers': (nm, None), 'springs': (nm, nseg)}
if ntri: want['surface'] = (nm, ntri)
slices = 0
for i, t in enumerate(tv):
    r.UpdatePipeline(t)
    mb = sm.Fetch(r)
    it = mb.NewIterator(); it.InitTraversal()
    seen = {}
    while not it.IsDoneWithTraversal():
        name = it.GetCurrentMetaData().Get(mb.NAME()) if it.GetCurrentMetaData() else ''
        seen[name] = dsa.WrapDataObject(it.GetCurrentDataObject())
        it.GoToNextItem()
    for part, (npts, ncell) in want.items():
        d = seen.get(part)
        check(d is not None, 'frame %d: no block %s (%s)' % (i, part, sorted(seen)))
        if d is None: continue
        check(d.GetNumberOfPoints() == npts, 'frame %d %s: %d points, expected %d' % (i, part, d.GetNumberOfPoints(), npts))
        if ncell is not None:
            check(d.GetNumberOfCells() == ncell, 'frame %d %s: %d cells, expected %d' % (i, part, d.GetNumberOfCells(), ncell))
        disp = d.PointData['displacement']
        check(disp is not None and disp.shape == (npts, 3), 'frame %d %s: displacement not %d x 3' % (i, part, npts))
        if disp is None: continue
        m = float(np.max(np.abs(np.asarray(disp))))
        if i == 0: check(m == 0, '%s: frame 0 displacement %g, expected 0' % (part, m))
        if i == len(tv) - 1: check(m > 0, '%s: last frame displacement 0' % part)
    for name, d in seen.items():
        if not name.startswith('slice_'): continue
        slices += 1
        n = d.GetNumberOfCells()
        v, p = d.CellData['velocity'], d.CellData['pressure']
        check(v is not None and v.shape == (n, 3), 'frame %d %s: velocity not %d x 3' % (i, name, n))
        check(p is not None and len(p) == n, 'frame %d %s: pressure not %d values' % (i, name, n))
check(slices >= len(tv), 'slices seen %d times in %d frames' % (slices, len(tv)))
print('check-paraview-run: %s: %d frames, parts %s and %d slice blocks, %d failures' % (os.path.basename(xdmf), len(tv), sorted(want), slices, fails))
view = GetActiveViewOrCreate('RenderView')
view.ViewSize = [800, 800]
view.ViewTime = tv[-1]
disp = Show(r, view)
ColorBy(disp, ('CELLS', 'velocity', 'Magnitude'))
disp.RescaleTransferFunctionToDataRange(True, False)
disp.SetScalarBarVisibility(view, True)
view.ResetCamera()
Render(view)
SaveScreenshot(png, view)
sys.stdout.flush()
os._exit(1 if fails else 0)  # skip the teardown: Xvfb's GLX aborts it after the PNG is written
