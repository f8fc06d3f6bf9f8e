"""Figure saving: PNG + SVG written atomically, dense artists rasterised, title required."""
import numpy as np
import pytest

from machdyn.plotting import new_figure, save_figure


def test_dense_mesh_is_rasterised_in_svg(tmp_path):
    fig, ax = new_figure()
    z = np.random.default_rng(0).random((400, 2000))  # 800 000 quads
    ax.pcolormesh(z)
    ax.set_title("machdyn demo — dense mesh")
    png = save_figure(fig, tmp_path, "mesh")
    assert png.is_file() and png.stat().st_size > 1000
    # a vector mesh of 8e5 quads is > 50 MB; rasterised it is an embedded image
    assert (tmp_path / "mesh.svg").stat().st_size < 5_000_000


def test_title_required(tmp_path):
    fig, ax = new_figure()
    ax.plot([0, 1])
    with pytest.raises(ValueError, match="no title"):
        save_figure(fig, tmp_path, "untitled")
    assert not list(tmp_path.iterdir())
