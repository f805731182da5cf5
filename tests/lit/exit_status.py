#!/usr/bin/env python3
"""exit_status.py N CMD [ARGS...]: run CMD, pass its output through, and exit 0
only if CMD exited with status N (lit's `not` cannot tell 1 from 2)."""
import subprocess
import sys

if len(sys.argv) < 3:
    sys.exit('usage: exit_status.py N CMD [ARGS...]')
want = int(sys.argv[1])
got = subprocess.run(sys.argv[2:]).returncode
if got != want:
    sys.stderr.write('exit_status.py: %s exited with %d, expected %d\n' % (sys.argv[2], got, want))
    sys.exit(1)
