"""Waits until the page answers at URL, while the server's process PID lives.

Usage: wait-served.py URL PID SECONDS. Exit 0 once the page (its title
names Moorlab) is served, saying how long that took (the page's build);
1 if the server exits first or SECONDS pass.
"""

import os
import sys
import time
import urllib.request

url, pid, limit = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
start = time.monotonic()
deadline = start + limit
while time.monotonic() < deadline:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        sys.exit(f"the page's server (pid {pid}) exited before serving {url}")
    try:
        with urllib.request.urlopen(url, timeout=10) as r:
            if r.status == 200 and b"moorlab" in r.read().lower():
                print(f"==> the page was built and served in {time.monotonic() - start:.1f} s")
                sys.exit(0)
    except OSError:
        pass
    time.sleep(2)
sys.exit(f"{url} did not answer in {limit:.0f} s")
