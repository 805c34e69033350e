//! The physics of the conjunctions, free of FMI: each module reads like the equations of its source.

pub mod bearing;
pub mod contact;
pub mod crank;
pub mod crank_train;
pub mod cylinder_pressure;
pub mod finite_bearing;
pub mod journal_orbit;
pub mod lubricant;
pub mod oscillator;
pub mod piston_dynamics;
pub mod reynolds;
pub mod ring;
pub mod short_bearing;
pub mod skirt;
pub mod skirt_film;
