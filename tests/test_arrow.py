"""`cosim run --traces arrow` (issue 17, item 5): results.arrow, read by pyarrow (the Apache
Arrow project's own implementation of the IPC file format, which this project did not write),
holds the same columns, in the same order, with the same values as results.csv of the same
run, bit for bit.

results.csv writes every f64 in shortest round-trip form (ryu) or as a whole number, so
Python's correctly rounded float() gives back the exact f64; the one value CSV cannot carry is
the sign of a zero (it writes -0.0 as `0`), so a CSV zero may be an Arrow -0.0 and nothing
else. The paper task has booleans and integers among its recorded variables (0/1 and whole
numbers in both files).
"""

import csv
import json
import struct
import subprocess

import pyarrow as pa
import pyarrow.ipc

from conftest import cosim_binary, root_dir, target_dir


def bits(x: float) -> int:
    return struct.unpack("<Q", struct.pack("<d", x))[0]


def run(out, *extra):
    subprocess.run(
        [str(cosim_binary()), "--fmu-dir", str(target_dir() / "fmu"), "run",
         str(root_dir() / "scenarios" / "paper.toml"), "--out", str(out), *extra],
        check=True, capture_output=True)


def test_arrow_traces_equal_the_csv_bit_for_bit(tmp_path):
    run(tmp_path / "csv")
    run(tmp_path / "arrow", "--traces", "arrow")
    assert not (tmp_path / "arrow" / "results.csv").exists()
    assert not (tmp_path / "csv" / "results.arrow").exists()
    with open(tmp_path / "csv" / "results.csv", newline="") as f:
        rows = list(csv.reader(f))
    header, rows = rows[0], rows[1:]
    with pa.OSFile(str(tmp_path / "arrow" / "results.arrow"), "rb") as f:
        table = pa.ipc.open_file(f).read_all()

    assert table.column_names == header
    assert header[0] == "time" and len(header) > 100
    assert all(field.type == pa.float64() and not field.nullable for field in table.schema)
    assert table.num_rows == len(rows) == 5001

    signed_zeros = 0
    for k, name in enumerate(header):
        column = table.column(k).to_pylist()
        for i, (arrow_value, text) in enumerate(zip(column, (r[k] for r in rows))):
            csv_value = float(text)
            if bits(arrow_value) == bits(csv_value):
                continue
            # The one loss of results.csv: -0.0 is written `0`.
            assert text == "0" and bits(arrow_value) == bits(-0.0), (name, i, text, arrow_value)
            signed_zeros += 1
    print(f"{len(header)} columns x {len(rows)} rows equal bit for bit; "
          f"{signed_zeros} CSV zeros are Arrow -0.0")

    # Both runs are the same run: metrics.json agrees but for the timings.
    def metrics(d):
        m = json.loads((tmp_path / d / "metrics.json").read_text())
        return {k: v for k, v in m.items()
                if not k.endswith("time") and "real_time" not in k and k != "steps_per_second"}

    assert metrics("csv") == metrics("arrow")
