"""The fmpy baseline of `cargo xtask bench`: times the Python Jacobi master of fmpy_master.py
(fmpy's FMU2Slave, the same exchange and recording as cosim) on a finished `cosim run`.

    python tests/bench_fmpy_master.py OUT_DIR [REPEAT]

Prints {"wall_s": median seconds of one run, "repeat": n} as JSON.
"""

import json
import statistics
import sys
import time

from fmpy_master import closed_loop, load_run


def main():
    out_dir = sys.argv[1]
    repeat = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    run, results = load_run(out_dir)
    walls = []
    for _ in range(repeat):
        t = time.perf_counter()
        closed_loop(run, results)
        walls.append(time.perf_counter() - t)
    print(json.dumps({"wall_s": statistics.median(walls), "repeat": repeat}))


if __name__ == "__main__":
    main()
