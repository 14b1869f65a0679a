"""Cooperative depth generation of BM2CP: LiDAR points (own and nearby) projected into an agent's cameras."""
