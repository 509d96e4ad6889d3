"""Bad input raises mrt.Error (with the C API's status name and a message
naming the bad field) or TypeError, never a crash or a silent result."""
import numpy as np
import pytest

import mrt


def make(context, **kw):
    args = dict(width=256, height=256, radius=13, device=context)
    args.update(kw)
    return mrt.Tracker(**args)


@pytest.mark.parametrize("width", [0, 255, -2])
def test_bad_width(context, width):
    with pytest.raises(mrt.Error) as e:
        make(context, width=width)
    assert e.value.status == "MRT_INVALID_DIMENSIONS"
    assert e.value.code == -2001
    assert "width" in e.value.message
    assert str(e.value).startswith("MRT_INVALID_DIMENSIONS: ")


def test_width_of_the_wrong_type(context):
    with pytest.raises(TypeError, match="width must be an int"):
        make(context, width="256")


def test_bad_bayer_name(context):
    with pytest.raises(mrt.Error) as e:
        make(context, bayer="XYZW")
    assert e.value.status == "MRT_INVALID_BAYER_PATTERN"
    assert "bayer" in e.value.message and "XYZW" in e.value.message


def test_bad_bayer_value(context):
    with pytest.raises(mrt.Error) as e:
        make(context, bayer=7)
    assert e.value.status == "MRT_INVALID_BAYER_PATTERN"


def test_radius_out_of_range(context):
    with pytest.raises(mrt.Error) as e:
        make(context, radius=1.0)
    assert e.value.status == "MRT_INVALID_PARAMETER"
    assert "radius" in e.value.message


def test_unknown_keyword(context):
    with pytest.raises(TypeError, match="radiuss"):
        make(context, radiuss=13)


def test_radius_given_twice(context):
    with pytest.raises(TypeError, match="radius_px"):
        make(context, radius_px=13)


def test_positional_arguments(context):
    with pytest.raises(TypeError, match="keywords"):
        mrt.Tracker(256, 256)


def test_color_out_of_range(context):
    with pytest.raises(mrt.Error) as e:
        make(context, colors=[(160, 20, 70, 256, 40, 255)])
    assert e.value.status == "MRT_INVALID_PARAMETER"
    assert "colors[0][3]" in e.value.message


def test_color_of_the_wrong_length(context):
    with pytest.raises(TypeError, match=r"colors\[0\] must hold 6"):
        make(context, colors=[(160, 20, 70)])


def test_unknown_device():
    with pytest.raises(mrt.Error) as e:
        mrt.Tracker(width=256, height=256, device="no such device anywhere")
    assert e.value.status == "MRT_DEVICE_NOT_FOUND"
    assert e.value.message  # the C API lists the devices it found


def test_device_of_the_wrong_type():
    with pytest.raises(TypeError, match="device"):
        mrt.Tracker(width=256, height=256, device=3)


@pytest.mark.parametrize("shape", [(128, 256), (256, 128), (256, 256, 3), (2, 256, 256)])
def test_frame_of_the_wrong_shape(context, shape):
    tracker = make(context)
    with pytest.raises(mrt.Error) as e:
        tracker.track(np.zeros(shape, np.uint8))
    assert e.value.status == "MRT_INVALID_DIMENSIONS"
    assert "frame has shape" in e.value.message and "(256, 256)" in e.value.message


@pytest.mark.parametrize("dtype", [np.float32, np.uint16, np.int8, np.bool_])
def test_frame_not_uint8(context, dtype):
    tracker = make(context)
    with pytest.raises(TypeError, match="uint8"):
        tracker.track(np.zeros((256, 256), dtype))


def test_frame_not_a_buffer(context):
    tracker = make(context)
    with pytest.raises(TypeError, match="buffer protocol"):
        tracker.track([[0] * 256] * 256)


def test_buffer_too_short(context):
    tracker = make(context)
    with pytest.raises(mrt.Error) as e:
        tracker.track(bytes(256 * 255))
    assert e.value.status == "MRT_INVALID_BUFFER_SIZE"
    assert "needs" in e.value.message


def test_tiles_not_four(context):
    tracker = make(context)
    with pytest.raises(TypeError, match="4 frames"):
        tracker.track_tiles([np.zeros((128, 128), np.uint8)] * 3)


def test_tile_of_the_wrong_shape(context):
    tracker = make(context)
    tiles = [np.zeros((128, 128), np.uint8)] * 3 + [np.zeros((128, 64), np.uint8)]
    with pytest.raises(mrt.Error) as e:
        tracker.track_tiles(tiles)
    assert e.value.status == "MRT_INVALID_DIMENSIONS"
    assert "tiles[3]" in e.value.message


def test_failed_call_keeps_the_last_results(context, small16):
    frames, truth = small16
    tracker = mrt.Tracker(width=1024, height=1024, radius=truth["radius_px"], device=context)
    assert tracker.frame_info is None and tracker.timings is None
    poses = tracker.track(frames[0][1])
    with pytest.raises(mrt.Error):
        tracker.track(np.zeros((8, 8), np.uint8))
    assert tracker.frame_info["robots"] == len(poses)
