//! What every rapier world of the simulator shares: the integration parameters.

use rapier2d_f64::prelude::{IntegrationParameters, Real};

/// The engine's integration parameters for steps of `dt` with `substeps` solver
/// iterations (at least one), at length unit `length_unit` (m, see
/// [`engine_length_unit`](super::engine_length_unit)).
pub(super) fn integration_parameters(
    dt: f64,
    substeps: usize,
    length_unit: f64,
) -> IntegrationParameters {
    let mut integration = IntegrationParameters {
        dt,
        length_unit,
        num_solver_iterations: substeps.max(1),
        // Fresh manifolds every step: recycled ones can report stale distances, and
        // collisions are judged from the distances.
        contact_recycling: false,
        ..IntegrationParameters::default()
    };
    integration.normalized_max_linear_velocity = Real::MAX;
    integration
}
