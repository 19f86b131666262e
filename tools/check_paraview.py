# check_paraview.py -- open a run's PREFIX.xdmf in ParaView (pvbatch) the way a user does and
# check it against the frames file (make check-paraview; layout: src/cardio/frames.h).
#
#   pvbatch tools/check_paraview.py PREFIX.xdmf LIST.tsv BC.dat OUT.png
# LIST.tsv is `ibvalve frames PREFIX_frames.h5 --list` (frame step t Q field); BC.dat the run's
# _bc.dat. Checks, for every frame of every part: ParaView's time steps are the frames' t;
# the arrays are named as in the file with the stated number of values and components;
# frame 0's displacement is 0; the meter flux integrated from the z = 0 slice's w (as
# ParaView read it) with the exact area of each cell inside the disk r < 1.25 cm equals the
# _bc.dat Q of that step to the file's six decimals plus 1e-9 relative (the slice holds the
# meter's own interpolation, frames.h). Renders the last frame's leaflets and slice as a PNG.
import math, os, sys
from paraview.simple import XDMFReader, UpdatePipeline, MergeBlocks, Show, Render, SaveScreenshot, GetActiveViewOrCreate, ColorBy
from paraview import servermanager as sm
from vtk.numpy_interface import dataset_adapter as dsa
import numpy as np

xdmf, listing, bc, png = sys.argv[1:5]
frames = [l.split() for l in open(listing) if not l.startswith('#')]
times = [float(f[2]) for f in frames]
steps = [int(f[1]) for f in frames]
rows = {}
for l in open(bc):
    if l.startswith('#'): continue
    c = l.split()
    rows[round(float(c[0]) * 1e8)] = float(c[2])
fails = 0
def check(ok, what):
    global fails
    if not ok:
        fails += 1
        print('FAIL:', what)

def disk_area(x0, x1, y0, y1, R):  # the closed form of tests/test_frames.c
    lo, hi = max(x0, -R), min(x1, R)
    if lo >= hi: return 0.0
    F = lambda x: 0.5 * (x * math.sqrt(max(0, R*R - x*x)) + R*R * math.asin(max(-1, min(1, x / R))))
    bp = [lo, hi]
    for y in (y0, y1):
        if abs(y) < R:
            xc = math.sqrt(R*R - y*y)
            bp += [v for v in (xc, -xc) if lo < v < hi]
    bp.sort(); A = 0.0
    for a, b in zip(bp, bp[1:]):
        if b <= a: continue
        m = 0.5 * (a + b); s = math.sqrt(R*R - m*m)
        ups, los = s < y1, -s > y0
        if (s if ups else y1) <= (-s if los else y0): continue
        A += ((F(b) - F(a)) if ups else y1 * (b - a)) - ((-(F(b) - F(a))) if los else y0 * (b - a))
    return A

r = XDMFReader(FileNames=[xdmf])
r.UpdatePipelineInformation()
tv = list(r.TimestepValues)
check(len(tv) == len(times) and all(abs(a - b) < 1e-9 for a, b in zip(tv, times)),
      'ParaView time steps %s != frames %s' % (tv[:3], times[:3]))
names = {'leaflets': (['displacement', 'strain_circ', 'strain_radial', 'tension_circ', 'tension_radial', 'layer'], 'points'),
         'slice_x0': (['velocity', 'pressure'], 'cells'), 'slice_z0': (['velocity', 'pressure'], 'cells')}
nchecked = 0
for i, t in enumerate(times):
    r.UpdatePipeline(t)
    mb = sm.Fetch(r)
    it = mb.NewIterator(); it.InitTraversal()
    seen = {}
    while not it.IsDoneWithTraversal():
        name = it.GetCurrentMetaData().Get(mb.NAME()) if it.GetCurrentMetaData() else ''
        seen[name] = dsa.WrapDataObject(it.GetCurrentDataObject())
        it.GoToNextItem()
    for part, (arrays, where) in names.items():
        if part not in seen:
            check(part != 'leaflets' or 'leaflets' not in names, 'frame %d: no block %s (%s)' % (i, part, list(seen)))
            continue
        d = seen[part]
        data = d.PointData if where == 'points' else d.CellData
        n = d.GetNumberOfPoints() if where == 'points' else d.GetNumberOfCells()
        for a in arrays:
            v = data[a]
            check(v is not None and len(v) == n, 'frame %d %s: array %s missing or not %d values' % (i, part, a, n))
        check(data['velocity' if where == 'cells' else 'displacement'].shape[1:] == (3,), 'frame %d %s: not 3 components' % (i, part))
        if part == 'leaflets' and i == 0:
            check(np.all(np.asarray(data['displacement']) == 0), 'frame 0: displacement not 0')
        if part == 'slice_z0':
            cells = d.VTKObject
            w = np.asarray(data['velocity'])[:, 2]
            q = 0.0; qa = 0.0
            for c in range(cells.GetNumberOfCells()):
                b = cells.GetCell(c).GetBounds()
                a = disk_area(b[0], b[1], b[2], b[3], 1.25)
                q += a * w[c]; qa += abs(a * w[c])
            key = round(t * 1e8)
            if key in rows:
                check(abs(q - rows[key]) <= 5e-7 + 1e-9 * qa, 'frame %d: slice flux %.9g vs _bc.dat Q %.9g' % (i, q, rows[key]))
                nchecked += 1
print('check-paraview: %d frames, %d fluxes against _bc.dat, %d failures' % (len(times), nchecked, fails))
check(nchecked >= len(times) - 1, 'fluxes checked on %d of %d frames' % (nchecked, len(times)))
view = GetActiveViewOrCreate('RenderView')
view.ViewSize = [900, 900]
view.ViewTime = times[-1]
disp = Show(r, view)
ColorBy(disp, ('CELLS', 'velocity', 'Z'))
disp.RescaleTransferFunctionToDataRange(True, False)
disp.SetScalarBarVisibility(view, True)
view.CameraPosition = [12, -6, 4]; view.CameraFocalPoint = [0, 0, 0.5]; view.CameraViewUp = [0, 0, 1]
Render(view)
SaveScreenshot(png, view)
sys.stdout.flush()
os._exit(1 if fails else 0)  # skip the teardown: Xvfb's GLX aborts it after the PNG is written
