"""Geometry: poses and rigid transforms, boxes and corners, rotated BEV IoU and NMS."""
