#!/usr/bin/python3
"""Builds a report-like page the way `odyn report` will: one self-contained
index.html with an inline <style>, an inline SVG plot, the inline player.js and
the GLB as base64 in <script type="application/octet-stream" id="odyn-glb">.

    make_sample_report.py GLB PLAYER_JS OUT.html [--variant good|throws|bad-glb|missing-file|no-player]

Standard library only. The variants exist to prove that check_report.mjs fails:
  throws        a page script throws after the player started (page error)
  bad-glb       the base64 data is not a GLB (the player logs console.error)
  missing-file  the page refers to an image that is not there (failed request)
  no-player     the page never calls odynPlayer (nothing is drawn)
"""
import argparse
import base64
import html
import json
import struct
import sys


def glb_time_range(glb):
    """The animation's time range, for the plot; (0, 0) without animation."""
    length = struct.unpack_from("<I", glb, 12)[0]
    doc = json.loads(glb[20:20 + length])
    if not doc.get("animations"):
        return 0.0, 0.0
    times = doc["accessors"][doc["animations"][0]["samplers"][0]["input"]]
    return times["min"][0], times["max"][0]


def svg_plot(t0, t1):
    """A small speed-over-time plot: 10 m/s, flat, like the sample car."""
    w, h, pad = 360, 160, 30
    x = lambda t: pad + (w - 2 * pad) * (t - t0) / ((t1 - t0) or 1)
    y = lambda v: h - pad - (h - 2 * pad) * v / 12.0
    points = " ".join("%.1f,%.1f" % (x(t0 + (t1 - t0) * k / 20), y(10.0)) for k in range(21))
    return (f'<svg class="plot" width="{w}" height="{h}" viewBox="0 0 {w} {h}" xmlns="http://www.w3.org/2000/svg">'
            f'<line x1="{pad}" y1="{h - pad}" x2="{w - pad}" y2="{h - pad}" stroke="#333"/>'
            f'<line x1="{pad}" y1="{pad}" x2="{pad}" y2="{h - pad}" stroke="#333"/>'
            f'<polyline points="{points}" fill="none" stroke="#c0392b" stroke-width="2"/>'
            f'<text x="{w / 2}" y="{h - 6}" text-anchor="middle" font-size="11">time [s]</text>'
            f'<text x="8" y="{pad - 10}" font-size="11">chassis speed [m/s]</text></svg>')


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("glb")
    ap.add_argument("player_js")
    ap.add_argument("out")
    ap.add_argument("--variant", default="good", choices=["good", "throws", "bad-glb", "missing-file", "no-player"])
    a = ap.parse_args()

    with open(a.glb, "rb") as f:
        glb = f.read()
    with open(a.player_js, encoding="utf-8") as f:
        player = f.read()
    # Inside a <script> element, '</script' ends it and '<!--' changes how the
    # parser looks for the end: the inlined player must contain neither.
    for bad in ("</script", "<!--"):
        if bad in player.lower():
            sys.exit("make_sample_report.py: player.js must not contain '%s': it is inlined in a <script> element" % bad)
    t0, t1 = glb_time_range(glb)
    data = glb if a.variant != "bad-glb" else b"this is not a GLB file at all" * 4
    b64 = base64.b64encode(data).decode("ascii")
    b64 = "\n".join(b64[i:i + 76] for i in range(0, len(b64), 76))  # line breaks are allowed

    start = ("odynPlayer(document.getElementById('odyn-view'),\n"
             "           odynBase64ToArrayBuffer(document.getElementById('odyn-glb').textContent));")
    if a.variant == "no-player":
        start = "/* the player is never started */"
    extra = ""
    if a.variant == "throws":
        extra = "<script>setTimeout(function () { null.boom(); }, 50);</script>"
    if a.variant == "missing-file":
        extra = '<img src="no-such-picture.png" alt="missing">'

    page = f"""<!doctype html>
<html lang="en"><head><meta charset="utf-8">
<title>odyn report: {html.escape(a.glb)}</title>
<style>
  body {{ font-family: sans-serif; margin: 16px; color: #222; }}
  h1 {{ font-size: 18px; }}
  canvas#odyn-view {{ width: 800px; height: 450px; border: 1px solid #ccc; display: block; }}
  .plot {{ margin: 8px 0; }}
</style></head>
<body>
<h1>odyn report (sample)</h1>
<p>Animation from {t0:g} s to {t1:g} s.</p>
<canvas id="odyn-view" width="800" height="450"></canvas>
{svg_plot(t0, t1)}
{extra}
<script type="application/octet-stream" id="odyn-glb">
{b64}
</script>
<script>
{player}
</script>
<script>
{start}
</script>
</body></html>
"""
    with open(a.out, "w", encoding="utf-8") as f:
        f.write(page)
    print("make_sample_report.py: wrote %s (%s, %d bytes)" % (a.out, a.variant, len(page)))


if __name__ == "__main__":
    sys.exit(main())
