//! The checks every mesh reader (OFF, OBJ, STL, PLY) makes alike on what it
//! reads: vertex counts that fit a `u32` index, faces of at least three
//! corners, 0-based vertex indices in range.

use crate::error::ReadErrorKind;

/// `count` as a `u32`, or [`ReadErrorKind::TooManyVertices`] when that many
/// vertices could not all be numbered by `u32` indices.
pub(crate) fn vertex_count(count: usize) -> Result<u32, ReadErrorKind> {
    u32::try_from(count).map_err(|_| ReadErrorKind::TooManyVertices)
}

/// Checks that a face has at least three corners.
pub(crate) fn check_face_len(corners: usize) -> Result<(), ReadErrorKind> {
    if corners < 3 {
        return Err(ReadErrorKind::FaceTooShort(corners));
    }
    Ok(())
}

/// Checks a 0-based index against the vertex count and narrows it to `u32`.
pub(crate) fn check_index(index: i64, count: usize) -> Result<u32, ReadErrorKind> {
    if index < 0 || index as u64 >= count as u64 {
        return Err(ReadErrorKind::IndexOutOfRange { index, count });
    }
    u32::try_from(index).map_err(|_| ReadErrorKind::IndexOutOfRange { index, count })
}
