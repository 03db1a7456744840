//! The exact Ferrari-Canny epsilon (`quality`), in one test binary: the hull walk against
//! brute force (`hull`), grasps against physics and a float computation (`grasp`), and
//! the lower bound over a region against sampled grasps (`region`).

mod grasp;
mod hull;
mod region;
