//! Forward kinematics derived step by step, as a textbook writes it.
//!
//! Not implemented yet.
