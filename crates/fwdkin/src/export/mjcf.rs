//! Any model as a MuJoCo MJCF document. Not implemented yet.
