"""Loads a run's particle series with ParaView (pvpython) and checks the particle count of the
last snapshot against summary.json."""
import json
import sys

from paraview.simple import PVDReader, servermanager  # noqa: E402

out = sys.argv[1]
reader = PVDReader(FileName=f"{out}/particles.pvd")
times = reader.TimestepValues
reader.UpdatePipeline(times[-1] if times else 0.0)
data = servermanager.Fetch(reader)
expected = json.load(open(f"{out}/summary.json"))["particles"]
got = data.GetNumberOfPoints()
print(f"ParaView read {len(times)} snapshots; the last has {got} particles (summary: {expected})")
sys.exit(0 if got == expected and data.GetPointData().GetArray("velocity") is not None else 1)
