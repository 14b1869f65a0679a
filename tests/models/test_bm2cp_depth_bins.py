import torch

from bm2cp.models.camera.depth_bins import DepthBins


def test_lid_edges_follow_the_linear_increasing_formula():
    bins = DepthBins(d_min=2.0, d_max=50.0, num_bins=48, mode="LID")
    i = torch.arange(49, dtype=torch.float64)
    ref = 2.0 + 48.0 * i * (i + 1) / (48 * 49)
    assert torch.allclose(bins.edges.double(), ref, atol=1e-5)
    widths = bins.edges[1:] - bins.edges[:-1]
    assert torch.all(widths[1:] > widths[:-1])  # widths grow linearly
    assert torch.allclose(widths[1:] - widths[:-1], (widths[1] - widths[0]).expand(47), atol=1e-4)


def test_index_of_edges_centres_and_out_of_range():
    bins = DepthBins(d_min=2.0, d_max=10.0, num_bins=4, mode="UD")
    d = torch.tensor([1.9, 2.0, 3.99, 4.0, 9.999, 10.0, float("inf"), float("nan")])
    assert bins.index(d).tolist() == [-1, 0, 0, 1, 3, -1, -1, -1]
    assert bins.index(bins.centers).tolist() == [0, 1, 2, 3]
    lid = DepthBins(d_min=2.0, d_max=50.0, num_bins=6)
    assert lid.index(lid.centers).tolist() == list(range(6))
    assert lid.index(lid.edges[:-1]).tolist() == list(range(6))  # an edge opens its bin
