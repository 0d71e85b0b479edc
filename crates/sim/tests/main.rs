//! Integration tests of fuzzymap-sim (one binary).

mod closed_loop;
mod friction;
mod mujoco;
mod nd_closed_loop;
mod non_idealities;
mod task_trajectories;
mod trajectories;
