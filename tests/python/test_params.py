"""Every mrt_params field is a Tracker keyword with mrt_params_default()'s
value, set by name."""
import mrt


def test_every_field_is_a_keyword_with_the_c_default(context):
    defaults = mrt.default_params()
    assert defaults["radius_px"] == 13.0 and defaults["bayer"] == "GRBG" and defaults["max_robots"] == 1024
    given = dict(defaults, width=256, height=256)
    tracker = mrt.Tracker(device=context, **given)
    assert tracker.params == dict(given, stride=256)  # stride 0 means width


def test_fields_set_by_name(context):
    tracker = mrt.Tracker(width=512, height=256, radius=17.5, bayer="rggb", detector="CHT", votes=32,
                          sobel_exact=True, decode_threads=1, device=context)
    p = tracker.params
    assert (p["width"], p["height"], p["radius_px"], p["bayer"], p["detector"]) == (512, 256, 17.5, "RGGB", "cht")
    assert (p["votes"], p["sobel_exact"], p["decode_threads"]) == (32, 1, 1)
    assert tracker.shape == (256, 512)


def test_colors_say_how_many(context):
    red, blue = (170, 10, 80, 255, 50, 255), (100, 130, 80, 255, 50, 255)
    one = mrt.Tracker(width=256, height=256, colors=[red], device=context).params
    assert one["num_colors"] == 1 and one["colors"][0] == red
    two = mrt.Tracker(width=256, height=256, colors=[red, blue], device=context).params
    assert two["num_colors"] == 2 and two["colors"] == [red, blue]


def test_numpy_scalars_are_numbers(context):
    import numpy as np

    p = mrt.Tracker(width=np.int64(256), height=np.uint16(128), radius=np.float32(12.5), votes=np.int32(32),
                    device=context).params
    assert (p["width"], p["height"], p["radius_px"], p["votes"]) == (256, 128, 12.5, 32)


def test_float_for_an_int_field_is_refused(context):
    import pytest

    with pytest.raises(TypeError, match="votes must be an int, not float"):
        mrt.Tracker(width=256, height=256, votes=16.0, device=context)
    with pytest.raises(TypeError, match="radius_px must be a number, not str"):
        mrt.Tracker(width=256, height=256, radius="13", device=context)
