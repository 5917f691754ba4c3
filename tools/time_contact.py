"""Times `railwear contact` batches: interleaved runs of several binaries on one batch, the user
CPU time of each run per case, and the load average before and after.

Usage: python3 tools/time_contact.py RUNS BATCH.json BINARY [BINARY ...]

Each round runs every binary once on BATCH.json (output discarded), in the order given, so a
change of the machine's load reaches all of them alike; the user time comes from the process'
own accounting (`os.wait4`, microseconds), not from the wall clock. Prints, per binary, the
minimum, median and maximum over the rounds in ms per case. The batch figures of
docs/performance.md (section `railwear contact` batches) were taken with RUNS = 6 on
`tools/contact_batch.py 500 b.json`.
"""
import json
import os
import subprocess
import sys


def main():
    args = sys.argv[1:]
    if len(args) < 3 or not args[0].isdigit() or int(args[0]) < 1:
        sys.exit(__doc__)
    runs, batch, binaries = int(args[0]), args[1], args[2:]
    with open(batch) as f:
        cases = json.load(f)
    n = len(cases) if isinstance(cases, list) else 1
    times = {b: [] for b in binaries}
    print("load average before: %.2f %.2f %.2f" % os.getloadavg())
    for _ in range(runs):
        for b in binaries:
            p = subprocess.Popen([b, "contact", batch], stdout=subprocess.DEVNULL)
            _, status, usage = os.wait4(p.pid, 0)
            if status != 0:
                sys.exit(f"{b} contact {batch}: exit status {status}")
            times[b].append(usage.ru_utime / n * 1e3)
    print("load average after: %.2f %.2f %.2f" % os.getloadavg())
    for b in binaries:
        v = sorted(times[b])
        print(f"{b}: ms per case min {v[0]:.3f} median {v[len(v) // 2]:.3f} max {v[-1]:.3f}")


if __name__ == "__main__":
    main()
