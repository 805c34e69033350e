//! Building blocks shared by FMU crates: the variable rows several FMUs declare alike and the
//! mapping of those values to the physics. (The FMI layer stays free of conjunctions and the
//! physics free of FMI; this is the glue they have in common.)

pub mod bearing;
pub mod crank_train;
pub mod piston_skirt;
pub mod ring_pack;
pub mod skirt_film;
