//! The case files the binary carries: the default case of `seawall run` with no case file,
//! and the scenes `seawall bench` and `seawall check` time.

/// `cases/dam_break_2d.yaml`: the Martin & Moyce (1952) dam break, the default case.
pub const DAM_BREAK_2D: &str = include_str!("../../../cases/dam_break_2d.yaml");
/// The path of [`DAM_BREAK_2D`] in the repository, naming it in errors.
pub const DAM_BREAK_2D_FILE: &str = "cases/dam_break_2d.yaml";
/// `cases/dam_break_3d.yaml`: the 3D dam break.
pub const DAM_BREAK_3D: &str = include_str!("../../../cases/dam_break_3d.yaml");
/// The path of [`DAM_BREAK_3D`] in the repository.
pub const DAM_BREAK_3D_FILE: &str = "cases/dam_break_3d.yaml";
