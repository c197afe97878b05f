#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Writes a photo-like 4096x4096 JPEG for the codec benchmark (no photo ships with Relief): octaves of
smooth noise in three correlated channels (stone-like texture at several scales), plus per-pixel sensor
noise, saved at quality 90 with 4:2:0 chroma like a camera. Seeded: the same file every time.

usage: make_photo.py OUT.jpg [SIZE]"""
import sys

import cv2
import numpy as np

out = sys.argv[1]
size = int(sys.argv[2]) if len(sys.argv) > 2 else 4096
rng = np.random.default_rng(4)
img = np.zeros((size, size), np.float32)
amp = 1.0
for cells in (4, 16, 64, 256, 1024):
    small = rng.standard_normal((cells, cells)).astype(np.float32)
    img += amp * cv2.resize(small, (size, size), interpolation=cv2.INTER_CUBIC)
    amp *= 0.55
img = (img - img.min()) / (img.max() - img.min())
tint = np.array([0.85, 0.95, 1.1], np.float32)  # BGR: warm stone
bgr = np.clip(img[..., None] * tint * 200 + 30 + rng.normal(0, 6, (size, size, 3)), 0, 255).astype(np.uint8)
cv2.imwrite(out, bgr, [cv2.IMWRITE_JPEG_QUALITY, 90])
