#!/usr/bin/python3
"""Checks that no page of the manual needs horizontal scrolling in a browser window 1,100 pixels
wide: each page is loaded by headless Chromium in an iframe of that width, and its scroll width
must not exceed its client width (a figure wider than the text column would make it so).

usage: check_page_widths.py HTML_DIR [CHROMIUM]
"""
import glob
import os
import re
import subprocess
import sys
import tempfile

html_dir = os.path.abspath(sys.argv[1])
chromium = sys.argv[2] if len(sys.argv) > 2 else "/usr/bin/chromium"
pages = sorted(glob.glob(os.path.join(html_dir, "*_manual.html"))) + [
    os.path.join(html_dir, name) for name in ("index.html", "design_notes.html")]
flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--allow-file-access-from-files", "--virtual-time-budget=5000", "--dump-dom"]
failures = 0
with tempfile.TemporaryDirectory() as work:
    for page in pages:
        wrapper = os.path.join(work, "wrapper.html")
        with open(wrapper, "w") as f:
            f.write('<html><body style="margin:0"><iframe id="f" src="file://%s" '
                    'style="width:1100px;height:900px;border:0"></iframe><div id="out">pending</div>'
                    '<script>document.getElementById("f").onload = function() {'
                    ' var d = this.contentDocument.documentElement;'
                    ' document.getElementById("out").textContent = "W=" + d.scrollWidth + " C=" + d.clientWidth; };'
                    '</script></body></html>' % page)
        done = subprocess.run([chromium] + flags + ["--user-data-dir=" + os.path.join(work, "profile"),
                                                    "file://" + wrapper],
                              stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, timeout=120)
        match = re.search(r"W=(\d+) C=(\d+)", done.stdout)
        if match is None:
            print("FAILED: %s: no width measured" % os.path.basename(page))
            failures += 1
            continue
        scroll, client = int(match.group(1)), int(match.group(2))
        ok = scroll <= client
        print("%s: %s scroll width %d, client width %d" % ("ok" if ok else "FAILED", os.path.basename(page),
                                                            scroll, client))
        failures += not ok
if len(pages) < 9:
    print("FAILED: %d pages found in %s, expected at least 9" % (len(pages), html_dir))
    failures += 1
sys.exit(1 if failures else 0)
