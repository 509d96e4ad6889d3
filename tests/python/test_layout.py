"""The structured dtypes are the C structs byte for byte (results are
copied from mrt_pose / mrt_rejection arrays as they are)."""
import mrt


def check_layout(dtype, layout):
    assert dtype.itemsize == layout["itemsize"]
    assert set(dtype.names) == set(layout["fields"]), "every C member a field, and no other"
    for name, (offset, size) in layout["fields"].items():
        field_dtype, field_offset = dtype.fields[name][:2]
        assert field_offset == offset, name
        assert field_dtype.itemsize == size, name


def test_pose_dtype_is_mrt_pose():
    check_layout(mrt.POSE_DTYPE, mrt._mrt.pose_layout())
    assert mrt.POSE_DTYPE.names == ("x", "y", "heading", "id", "color", "confidence", "radius",
                                    "field_x", "field_y", "field_heading", "camera", "camera_mask")


def test_rejection_dtype_is_mrt_rejection():
    check_layout(mrt.REJECTION_DTYPE, mrt._mrt.rejection_layout())


def test_reason_names_come_from_the_library():
    assert mrt.REJECT_REASONS[0] == "no ring"
    assert len(mrt.REJECT_REASONS) == len(set(mrt.REJECT_REASONS)) == 12


def test_version_is_the_headers():
    assert mrt.version() == mrt._mrt.HEADER_VERSION == mrt.__version__
