#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The peer of `relief gen --in PHOTO grayscale normal --out N.png` written with OpenCV, as a user would:
cv2.imread, the average of the channels, cv2.Sobel, n = normalize(-s*dh/dx, -s*dh/dup, 1), Relief's 8-bit
encoding round(128 + 127 n), cv2.imwrite (OpenCV's default PNG settings). Same strength and the same
Sobel scaling as relief's defaults (sobel, strength 2, kernel sums divided by 8, clamped edges), so the two
outputs agree to a code. Prints the load, compute and save times like `relief gen --verbose`.

usage: gen_peer_opencv.py PHOTO OUT.png [STRENGTH]"""
import sys
import time

import cv2
import numpy as np


def main():
    photo, out = sys.argv[1], sys.argv[2]
    strength = float(sys.argv[3]) if len(sys.argv) > 3 else 2.0
    t0 = time.perf_counter()
    bgr = cv2.imread(photo, cv2.IMREAD_COLOR)
    if bgr is None:
        sys.exit(f"{photo}: cannot read")
    t1 = time.perf_counter()
    height = cv2.transform(bgr.astype(np.float32), np.full((1, 3), 1.0 / (3 * 255), np.float32))  # (r+g+b)/3 in [0,1]
    # Sobel with replicated borders, / 8 as relief's sobel; row 0 is the top, so up = -dy.
    dx = cv2.Sobel(height, cv2.CV_32F, 1, 0, ksize=3, scale=strength / 8.0, borderType=cv2.BORDER_REPLICATE)
    dy = cv2.Sobel(height, cv2.CV_32F, 0, 1, ksize=3, scale=strength / 8.0, borderType=cv2.BORDER_REPLICATE)
    inv = 1.0 / np.sqrt(dx * dx + dy * dy + 1.0)
    # n = (-dx, +dy, 1) / len (OpenGL green: +y up); code = round(128 + 127 n); OpenCV writes BGR.
    code = lambda n: np.clip(np.rint(128.0 + 127.0 * n), 1, 255).astype(np.uint8)
    normal = cv2.merge([code(inv), code(dy * inv), code(-dx * inv)])
    t2 = time.perf_counter()
    if not cv2.imwrite(out, normal):
        sys.exit(f"{out}: cannot write")
    t3 = time.perf_counter()
    print(f"load {t1 - t0:.3f} s, compute {t2 - t1:.3f} s, save {t3 - t2:.3f} s")


if __name__ == "__main__":
    main()
