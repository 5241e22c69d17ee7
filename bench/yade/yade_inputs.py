"""What both Yade scripts of bench/yade read: the packing text file (bench/yade/packing_text.hpp) and the
capillary tables M(r=1) ... M(r=10) (written by `wetdem bridge-yade-tables`)."""
import os
import sys

TABLE_NAMES = ['M(r=%s)' % r for r in ('1', '1.1', '1.25', '1.5', '1.75', '2', '3', '4', '5', '10')]


def read_packing(path, prog):
    """'# cell LX LY LZ' (m) and one 'x y z r' line (m) per sphere; exits naming the file on a bad one."""
    cell, spheres = None, []
    with open(path) as f:
        for no, line in enumerate(f, 1):
            s = line.strip()
            if not s:
                continue
            if s.startswith('#'):
                w = s[1:].split()
                if len(w) == 4 and w[0] == 'cell':
                    cell = tuple(float(v) for v in w[1:])
                continue
            values = s.split()
            if len(values) != 4:
                sys.exit('%s: %s line %d: expected "x y z r" (m)' % (prog, path, no))
            spheres.append(tuple(float(v) for v in values))
    if cell is None:
        sys.exit('%s: %s has no "# cell LX LY LZ" line' % (prog, path))
    if not spheres:
        sys.exit('%s: %s has no spheres' % (prog, path))
    return cell, spheres


def require_tables(directory, prog):
    """Yade silently gives zero forces without its tables: refuse to start instead."""
    missing = [t for t in TABLE_NAMES if not os.path.isfile(os.path.join(directory, t))]
    if missing:
        sys.exit('%s: %s lacks %s: Yade would silently give zero forces' % (prog, directory, ', '.join(missing)))
