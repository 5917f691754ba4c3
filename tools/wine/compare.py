"""Compares two runs of tools/wine/driver.c (linux64 natively, win64 under wine): the statuses of
every call they print must be the same, and every output must agree within a relative tolerance
(default 1e-9). Prints the largest difference. Usage: compare.py LINUX.txt WINDOWS.txt [TOL]"""
import sys


def read(path):
    statuses, outputs, other = {}, {}, []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if parts[:1] == ["status"] and len(parts) == 3:
                statuses[parts[1]] = int(parts[2])
            elif parts[:1] == ["out"] and len(parts) == 4:
                outputs[int(parts[1])] = float(parts[2])
            elif parts:
                other.append(line.rstrip())
    return statuses, outputs, other


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    tol = float(sys.argv[3]) if len(sys.argv) == 4 else 1e-9
    (s_lin, o_lin, x_lin), (s_win, o_win, x_win) = read(sys.argv[1]), read(sys.argv[2])
    bad = []
    if not s_lin or not o_lin:
        bad.append(f"{sys.argv[1]}: no statuses or outputs")
    for name in sorted(set(s_lin) | set(s_win)):
        a, b = s_lin.get(name), s_win.get(name)
        if a != b:
            bad.append(f"status {name}: linux64 {a}, win64 {b}")
    if set(o_lin) != set(o_win):
        bad.append(f"the runs print different outputs ({len(o_lin)} and {len(o_win)})")
    worst, worst_vr, exact = 0.0, None, 0
    for vr in sorted(set(o_lin) & set(o_win)):
        a, b = o_lin[vr], o_win[vr]
        if a == b or (a != a and b != b):
            exact += 1
            continue
        scale = max(abs(a), abs(b))
        rel = abs(a - b) / scale if scale > 0 else float("inf")
        if not rel <= worst:
            worst, worst_vr = rel, vr
        if not rel <= tol:
            bad.append(f"output vr {vr}: linux64 {a!r}, win64 {b!r} (relative {rel:.3g})")
    print(f"compare: {len(s_lin)} statuses, all equal" if not any(b.startswith("status") for b in bad)
          else "compare: statuses differ")
    where = f" (value reference {worst_vr}: {o_lin[worst_vr]!r} and {o_win[worst_vr]!r})" if worst_vr is not None else ""
    print(f"compare: {len(o_lin)} outputs, {exact} bit-identical, largest relative difference "
          f"{worst:.3g}{where}, tolerance {tol:g}")
    if bad:
        for b in bad[:20]:
            print(f"compare: {b}", file=sys.stderr)
        sys.exit(1)
    print("compare: linux64 and win64 agree")


if __name__ == "__main__":
    main()
