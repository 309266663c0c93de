"""Edge (marking-pixel) detection on the cropped camera image.

A marking is a bright stripe narrower than a known width on a darker road. A morphological
top-hat (image minus its opening) keeps exactly the bright structures the kernel does not fit in,
so with a kernel of twice the marking's pixel extent (different per image band, from the ground
lookup) markings of any orientation survive and large bright areas (a white image, obstacle
faces) do not. Thresholding it gives the thesis's edge image with `maxLineWidth` made metric.
"""
from __future__ import annotations

import cv2
import numpy as np

from road_detection.ground_lookup import GroundLookup

CHANNELS = {"rgb8": 3, "bgr8": 3, "rgba8": 4, "bgra8": 4, "mono8": 1, "8UC1": 1, "8UC3": 3}


class ImageFormatError(ValueError):
    """The image cannot be interpreted; the message says which field is wrong."""


def to_gray(data: bytes | np.ndarray, encoding: str, width: int, height: int, step: int,
            rows: tuple[int, int] | None = None, cols: tuple[int, int] | None = None) -> np.ndarray:
    """An 8-bit gray view/copy of a sensor_msgs/Image's pixel buffer (of rows × cols only, if given)."""
    if encoding not in CHANNELS:
        raise ImageFormatError(f"image encoding '{encoding}' is not supported "
                               f"(supported: {', '.join(sorted(CHANNELS))})")
    ch = CHANNELS[encoding]
    if width <= 0 or height <= 0:
        raise ImageFormatError(f"image size {width}x{height} is empty")
    if step < width * ch:
        raise ImageFormatError(f"image step {step} is less than width*channels = {width * ch}")
    buf = np.frombuffer(data, np.uint8)
    if buf.size < step * height:
        raise ImageFormatError(f"image data has {buf.size} bytes, step*height needs {step * height}")
    img = buf[:step * height].reshape(height, step)[:, :width * ch].reshape(height, width, ch)
    if rows is not None or cols is not None:
        (r0, r1), (c0, c1) = rows or (0, height), cols or (0, width)
        img = img[r0:r1, c0:c1]
    if ch == 1:
        return img[:, :, 0]
    code = {"rgb8": cv2.COLOR_RGB2GRAY, "8UC3": cv2.COLOR_BGR2GRAY, "bgr8": cv2.COLOR_BGR2GRAY,
            "rgba8": cv2.COLOR_RGBA2GRAY, "bgra8": cv2.COLOR_BGRA2GRAY}[encoding]
    return cv2.cvtColor(img, code)


class EdgeDetector:
    def __init__(self, lookup: GroundLookup, threshold: int = 60) -> None:
        if not 1 <= threshold <= 254:
            raise ValueError(f"edge threshold must be within [1, 254] gray levels, got {threshold}")
        self.lookup = lookup
        self.threshold = int(threshold)
        self._kernels = {b.kernel: cv2.getStructuringElement(cv2.MORPH_RECT, b.kernel) for b in lookup.bands}

    def crop(self, gray: np.ndarray) -> np.ndarray:
        lk = self.lookup
        if gray.shape != (lk.height, lk.width):
            raise ImageFormatError(f"image is {gray.shape[1]}x{gray.shape[0]}, camera_info says "
                                   f"{lk.width}x{lk.height}")
        return gray[slice(*lk.rows), slice(*lk.cols)]

    def detect(self, gray_crop: np.ndarray) -> np.ndarray:
        """Edge mask (uint8 0/255) of the crop: pixels of bright stripes up to the marking width."""
        out = np.zeros(gray_crop.shape, np.uint8)
        h = gray_crop.shape[0]
        for b in self.lookup.bands:
            pad = b.kernel[1] // 2 + 1
            r0, r1 = max(0, b.row0 - pad), min(h, b.row1 + pad)
            tophat = cv2.morphologyEx(gray_crop[r0:r1], cv2.MORPH_TOPHAT, self._kernels[b.kernel],
                                      borderType=cv2.BORDER_REPLICATE)
            band = tophat[b.row0 - r0:b.row1 - r0]
            cv2.threshold(band, self.threshold, 255, cv2.THRESH_BINARY, dst=out[b.row0:b.row1])
        out[~self.lookup.inside] = 0
        return out
