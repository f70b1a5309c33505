#!/usr/bin/env python3
"""Makes the translucent test images and pixelmatch's answers for them (tests/cli_diff.rs).

pixelmatch here is the Python port of pixelmatch 5 (`pip install pixelmatch pillow`), which
computes what the JavaScript original does; node is not needed. Run from the repository root:

    python3 benches/peers/pixelmatch_fixtures.py

It writes tests/data/diff/{alpha_a,alpha_b,opaque_white,transparent_black,half_red,half_blue}.png,
the diff images pixelmatch draws for three cases (tests/data/diff/pixelmatch_*.png), and prints
the counts that tests/cli_diff.rs freezes.
"""
from PIL import Image
from pixelmatch.core import pixelmatch

D = "tests/data/diff/"
W, H = 64, 48


def save(name, f):
    im = Image.new("RGBA", (W, H))
    im.frombytes(bytes(v for y in range(H) for x in range(W) for v in f(x, y)))
    im.save(D + name)


def disc(x, y):
    return (x - 32) ** 2 + (y - 24) ** 2 < 200


save("alpha_a.png", lambda x, y: (200, 30 + 2 * y, 60, (x * 4) % 256))
save("alpha_b.png", lambda x, y: (200, 30 + 2 * y, 60, min(255, (x * 4) % 256 + 40) if disc(x, y) else (x * 4) % 256))
save("opaque_white.png", lambda x, y: (255, 255, 255, 255))
save("transparent_black.png", lambda x, y: (0, 0, 0, 0))
save("half_red.png", lambda x, y: (255, 0, 0, 128))
save("half_blue.png", lambda x, y: (0, 0, 255, 128))


def flat(p):
    im = Image.open(D + p).convert("RGBA")
    return list(im.tobytes()), im.size


CASES = [
    ("alpha_a.png", "alpha_b.png", {}, None),
    ("alpha_a.png", "alpha_b.png", {"includeAA": True}, None),
    ("alpha_a.png", "alpha_b.png", {"threshold": 0.05}, "pixelmatch_alpha_t005.png"),
    ("transparent_black.png", "opaque_white.png", {}, None),
    ("half_red.png", "half_blue.png", {}, None),
    ("alpha_a.png", "opaque_white.png", {}, None),
    ("base.png", "transparent.png", {}, None),
    ("base.png", "moved_0.3px.png", {"alpha": 0.5, "aa_color": (0, 192, 0), "diff_color": (255, 0, 255)}, "pixelmatch_options.png"),
    ("base.png", "moved_2px.png", {"diff_mask": True}, "pixelmatch_mask.png"),
]
for a, b, kw, out in CASES:
    pa, (w, h) = flat(a)
    pb, _ = flat(b)
    img = [0] * (4 * w * h)
    n = pixelmatch(pa, pb, w, h, output=img, **kw)
    if out:
        Image.frombytes("RGBA", (w, h), bytes(img)).save(D + out)
    print(a, b, kw, n)
