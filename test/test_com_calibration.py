"""The eq. 4 COM model, fitted to pinocchio's whole-body COM, and what its x offset buys."""

import numpy as np

from dmp_kick.core.cart_table import fit_com_model
from dmp_kick.core.com_calibration import calibrated_com_model, sample_postures


def test_fit_residual_is_below_3_mm_on_a_held_out_kick() -> None:
    model, report = calibrated_com_model()
    assert report.n_held_out > 50
    assert report.rms_held_out_x < 0.003 and report.rms_held_out_y < 0.003
    # The pelvis carries most of the mass; the kicking foot the lower leg's share.
    assert 0.6 < model.k1 < 0.9 and 0.6 < model.k3 < 0.9
    assert 0.05 < model.k2 < 0.25 and 0.05 < model.k4 < 0.25
    # The pendulum length is the COM height of a NAO with bent knees.
    assert 0.24 < model.l < 0.29
    assert report.height_std < 0.01


def test_the_paper_x_model_without_offset_misses_the_com_by_centimetres() -> None:
    pelvis, foot, _, com = sample_postures(kicks_per_style=2)
    design = np.column_stack([pelvis[:, 0], foot[:, 0]])
    coefficients, *_ = np.linalg.lstsq(design, com[:, 0], rcond=None)
    rms_without_offset = float(np.sqrt(np.mean((design @ coefficients - com[:, 0]) ** 2)))
    _, report = fit_com_model(pelvis, foot, com)
    assert rms_without_offset > 0.01
    # 11 mm against 1.3 mm with the instep, quick and power kicks' postures.
    assert report.rms_in_sample_x < 0.15 * rms_without_offset
