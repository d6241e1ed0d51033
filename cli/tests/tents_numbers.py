"""Exact numbers from the files `tents pitch` writes, for the shell tests: decimals, p/q and
C99 hex floats as Fractions, and VTU DataArrays in ascii or inline base64 (a UInt64 byte
count, then little-endian Float64 or Int64 values)."""
import base64
import re
import struct
from fractions import Fraction


def num(token):
    """One number exactly (tents writes C99 hex floats where a short decimal is not exact)."""
    return Fraction(float.fromhex(token)) if "x" in token.lower() else Fraction(token)


def vtu_rows(text, name):
    """The rows of the DataArray called NAME (one list per tuple), or None if there is none."""
    m = re.search(r'<DataArray([^>]*)Name="%s"([^>]*)>(.*?)</DataArray>' % name, text, re.S)
    if m is None:
        return None
    attrs = m.group(1) + m.group(2)
    if 'format="binary"' in attrs:
        raw = base64.b64decode("".join(m.group(3).split()))[8:]
        c = re.search(r'NumberOfComponents="(\d+)"', attrs)
        comps = int(c.group(1)) if c else 1
        vals = struct.unpack("<%d%s" % (len(raw) // 8, "d" if "Float64" in attrs else "q"), raw)
        return [[Fraction(v) for v in vals[i:i + comps]] for i in range(0, len(vals), comps)]
    return [[num(x) for x in line.split()] for line in m.group(3).split("\n") if line.strip()]
