#!/usr/bin/python3
"""Checks odyn's HDF5 results against its CSV results of the same run, with h5py (Debian's
python3-h5py, not odyn's code): every CSV column is a dataset of the same values (bit for bit:
the CSV is written at round-trip precision), with the unit of the CSV header as its `unit`
attribute and the channel name as `name`.

  check_hdf5.py same CSV H5          the two files hold the same channels and values
  check_hdf5.py readable H5 MIN_ROWS the file opens and every dataset has MIN_ROWS rows or more,
                                     all of equal length (a failed or killed run)
"""
import csv
import sys

import h5py
import numpy as np


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    names = [h[: h.rindex(" [")] for h in header]
    units = [h[h.rindex(" [") + 2 : -1] for h in header]
    values = np.array([[float(x) for x in r] for r in body]).reshape(len(body), len(header))
    return names, units, values


def dataset_name(channel):
    return channel.replace("%", "%25").replace("/", "%2F")


def attr(ds, key):
    v = ds.attrs[key]
    return v.decode() if isinstance(v, bytes) else str(v)


def same(csv_path, h5_path):
    names, units, values = read_csv(csv_path)
    with h5py.File(h5_path, "r") as f:
        if sorted(f.keys()) != sorted(dataset_name(n) for n in names):
            extra = set(f.keys()) ^ {dataset_name(n) for n in names}
            sys.exit(f"FAIL: datasets and CSV columns differ: {sorted(extra)[:10]}")
        for k, (n, u) in enumerate(zip(names, units)):
            ds = f[dataset_name(n)]
            if attr(ds, "unit") != u or attr(ds, "name") != n:
                sys.exit(f"FAIL: {n}: attributes unit={attr(ds, 'unit')!r} name={attr(ds, 'name')!r}, CSV [{u}]")
            data = ds[()]
            if data.shape != (values.shape[0],):
                sys.exit(f"FAIL: {n}: {data.shape[0]} rows in HDF5, {values.shape[0]} in CSV")
            if not np.array_equal(data, values[:, k], equal_nan=True):
                i = int(np.argmax(data != values[:, k]))
                sys.exit(f"FAIL: {n} row {i}: HDF5 {data[i]!r}, CSV {values[i, k]!r}")
            if ds.compression != "gzip":
                sys.exit(f"FAIL: {n} is not compressed ({ds.compression})")
    print(f"same: {len(names)} channels x {values.shape[0]} rows equal in {csv_path} and {h5_path}")


def readable(h5_path, min_rows):
    with h5py.File(h5_path, "r", swmr=True) as f:
        lengths = {f[k].shape[0] for k in f.keys()}
        if len(lengths) != 1:
            sys.exit(f"FAIL: datasets of unequal lengths {sorted(lengths)[:5]}")
        n = lengths.pop()
        if n < min_rows:
            sys.exit(f"FAIL: {n} rows, expected at least {min_rows}")
        t = f["time"][()]
        if not (np.all(np.isfinite(t)) and np.all(np.diff(t) > 0)):
            sys.exit("FAIL: time is not finite and increasing")
    print(f"readable: every dataset has {n} rows in {h5_path}, t up to {t[-1] if n else 0}")


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "same":
        same(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 4 and sys.argv[1] == "readable":
        readable(sys.argv[2], int(sys.argv[3]))
    else:
        sys.exit(__doc__)
