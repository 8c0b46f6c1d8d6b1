"""The NumPy + SciPy side of `npm run bench:data`: the same work as ARCBALL's data worker, timed per stage.

    text (t, x, y, z, w per row) -> quaternions -> Euler angles, intrinsic 'ZYX', degrees -> CSV text

Usage: python3 scipy_bench.py INPUT.csv OUTPUT.csv; prints the stage times (seconds, wall clock and CPU) as one
JSON line.
savetxt writes '%.17g': 17 significant digits always read back as the same float64, as ARCBALL's shortest
round-trip decimals do (those are never longer, and usually shorter: 0.1 instead of 0.10000000000000001).
"""

import json
import sys
import time

import numpy as np
import scipy
from scipy.spatial.transform import Rotation


def main(source: str, target: str) -> None:
    t0, c0 = time.perf_counter(), time.process_time()
    data = np.loadtxt(source, delimiter=",", skiprows=1)
    t1, c1 = time.perf_counter(), time.process_time()
    # SciPy's quaternions are scalar last (x, y, z, w), as the columns are; from_quat normalizes each row.
    angles = Rotation.from_quat(data[:, 1:5]).as_euler("ZYX", degrees=True)
    t2, c2 = time.perf_counter(), time.process_time()
    np.savetxt(
        target,
        np.column_stack([data[:, 0], angles]),
        fmt="%.17g",
        delimiter=",",
        header="t,ZYX_1_z_deg,ZYX_2_y_deg,ZYX_3_x_deg",
        comments="",
    )
    t3, c3 = time.perf_counter(), time.process_time()
    print(json.dumps({
        "rows": int(data.shape[0]),
        "wall": {"loadtxt": t1 - t0, "convert": t2 - t1, "savetxt": t3 - t2, "total": t3 - t0},
        "cpu": {"loadtxt": c1 - c0, "convert": c2 - c1, "savetxt": c3 - c2, "total": c3 - c0},
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "python": sys.version.split()[0],
    }))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
