//! Worked examples of plugins a swarm researcher writes: a sensor of their own
//! ([`ProximityRingPlugin`], a ring of noisy proximity readings like an e-puck's infrared
//! sensors) and a controller that reads it ([`DispersionPlugin`], robots spreading out to
//! cover an area, kept off obstacles by the paper's obstacle term). `plugins/README.md`
//! walks through both.

mod dispersion;
mod proximity_ring;

pub use dispersion::{
    Dispersion, DispersionPlugin, SUMMARY_SECTION, disperse, write_dispersion_summary,
};
pub use proximity_ring::{ProximityReadings, ProximityRing, ProximityRingPlugin, sense_proximity};

/// This crate's plugins, in build order (the sensor before the controller that reads it).
pub fn example_plugins() -> Vec<Box<dyn swarmsim_api::Plugin>> {
    vec![Box::new(ProximityRingPlugin), Box::new(DispersionPlugin)]
}
