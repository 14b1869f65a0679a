"""Geometry: poses and rigid transforms, the BEV grid, boxes and corners, rotated BEV IoU and NMS."""
