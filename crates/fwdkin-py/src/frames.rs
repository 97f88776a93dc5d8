//! Which frames a call computes: `frame=NAME` (one), `frames=[...]`,
//! `frames="all"` (every frame in `model.frames` order) or `frames="ee"`
//! (the end effectors), or by default the model's one end effector.

use crate::errors::{error, to_py, value_error};
use fwdkin::{FrameId, Model};
use pyo3::prelude::*;

/// The frames of a call, and whether the result has a frame axis.
pub enum Selection {
    /// One frame: results without a frame axis.
    One(FrameId),
    /// Several frames: results with an axis of length `len`.
    Many(Vec<FrameId>),
}

impl Selection {
    /// The frames.
    pub fn indices(&self) -> Vec<FrameId> {
        match self {
            Selection::One(f) => vec![*f],
            Selection::Many(fs) => fs.clone(),
        }
    }

    /// The result's trailing shape for `per` (e.g. `[4, 4]`): with a frame axis for several.
    pub fn tail(&self, per: &[usize]) -> Vec<usize> {
        match self {
            Selection::One(_) => per.to_vec(),
            Selection::Many(fs) => std::iter::once(fs.len())
                .chain(per.iter().copied())
                .collect(),
        }
    }
}

/// The model's one end-effector frame (`tool`, or its one leaf link).
pub fn default_frame(model: &Model) -> PyResult<FrameId> {
    let ee = model.end_effector_frames();
    match ee.as_slice() {
        [one] => Ok(*one),
        [] => Err(error(format!(
            "model '{}' has no end-effector frame; choose one with frame=NAME (see model.frames)",
            model.name()
        ))),
        several => Err(error(format!(
            "model '{}' has several end-effector frames ({}); choose one with frame=NAME, or frames='ee' for all",
            model.name(),
            several.iter().map(|&f| model.frames()[f.index()].name.as_str()).collect::<Vec<_>>().join(", ")
        ))),
    }
}

/// A frame by name, or the default end effector.
pub fn one(model: &Model, frame: Option<&str>) -> PyResult<FrameId> {
    match frame {
        Some(name) => model.frame_id(name).map_err(to_py),
        None => default_frame(model),
    }
}

/// The selection of `frame=` and `frames=` (at most one of them given).
pub fn select(
    model: &Model,
    frame: Option<&str>,
    frames: Option<&Bound<'_, PyAny>>,
) -> PyResult<Selection> {
    let Some(frames) = frames else {
        return one(model, frame).map(Selection::One);
    };
    if frame.is_some() {
        return Err(value_error("give frame=NAME or frames=[...], not both"));
    }
    if let Ok(word) = frames.extract::<String>() {
        return match word.as_str() {
            "all" => Ok(Selection::Many(model.frame_ids().collect())),
            "ee" => {
                let ee = model.end_effector_frames();
                if ee.is_empty() {
                    return Err(error(format!("model '{}' has no end-effector frame", model.name())));
                }
                Ok(Selection::Many(ee))
            }
            other => Err(value_error(format!(
                "frames='{other}': expected 'all', 'ee' or a list of frame names (frame='{other}' for one frame)"
            ))),
        };
    }
    let names: Vec<String> = frames
        .extract()
        .map_err(|_| value_error("frames: expected 'all', 'ee' or a list of frame names"))?;
    let indices = names
        .iter()
        .map(|n| model.frame_id(n).map_err(to_py))
        .collect::<PyResult<Vec<_>>>()?;
    Ok(Selection::Many(indices))
}
