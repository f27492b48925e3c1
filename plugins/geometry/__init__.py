"""Image geometry shared by the detectors of `uibvs_plugins.detectors`, by topic.

Conventions: images are RGB uint8 (H, W, 3); HSV follows OpenCV (H 0–179, S and V 0–255); points
are (u, v) = (column, row) floats with (0, 0) the centre of the top-left pixel, as `cv2.moments`,
`cv2.findContours`, `cv2.HoughLines` and `cv2.remap` use. Sub-pixel accuracy comes from the
colours (coverage), not from the thresholded masks; docs/detectors.md says how each detector uses it.
"""
