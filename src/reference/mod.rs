//! The reference integrator: the paper's controller on exact sensing, without a physics
//! engine; the speed limit the full pipeline is measured against.

mod reference_groups;
mod reference_integrator;

pub use reference_groups::ReferenceGroupFigures;
pub use reference_integrator::ReferenceIntegrator;
