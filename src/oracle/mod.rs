//! The exact oracle for float tools: their claims about single grasps (a verdict each) and
//! about regions (boxes or rectangles of grasps), decided exactly, with the confusion table
//! or a counterexample. The command line (`certify-grasp oracle`) and the Python bindings
//! print or return these reports; the claims come from `formats`.

pub mod grasps;
pub mod quality;
pub mod regions;
