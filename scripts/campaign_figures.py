#!/usr/bin/python3
"""Small copies of a campaign's figure images for a docs page: each PNG scaled to at most WIDTH
pixels wide (Lanczos) and stored with a 256-colour palette, so that it stays under ~200 kB.

    scripts/campaign_figures.py [--width W] SRC.png DST.png [SRC.png DST.png ...]
"""
import argparse
import os
import sys

from PIL import Image


def shrink(src, dst, width):
    with Image.open(src) as im:
        im = im.convert("RGB")
        if im.width > width:
            im = im.resize((width, round(im.height * width / im.width)), Image.LANCZOS)
        # Median cut over the picture's own colours: no dithering noise, the same bytes each time.
        small = im.quantize(colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
        os.makedirs(os.path.dirname(dst) or ".", exist_ok=True)
        part = f"{dst}.{os.getpid()}.part"
        small.save(part, format="PNG", optimize=True)
        os.replace(part, dst)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--width", type=int, default=640)
    ap.add_argument("pairs", nargs="+", metavar="SRC DST")
    a = ap.parse_args(argv)
    if len(a.pairs) % 2 or a.width < 16:
        print("campaign_figures: error: give SRC DST pairs and --width >= 16", file=sys.stderr)
        return 2
    for src, dst in zip(a.pairs[::2], a.pairs[1::2]):
        if not os.path.isfile(src):
            print(f"campaign_figures: error: {src}: no such image; remedy: run the campaign's "
                  "render rules first", file=sys.stderr)
            return 2
        shrink(src, dst, a.width)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
