//! The plugins this build of swarmsim links, as `[plugins.<name>]` tables may name them.

use swarmsim_api::Plugin;

/// Every available plugin, in name order.
pub fn available_plugins() -> Vec<Box<dyn Plugin>> {
    vec![
        Box::new(swarmsim_flocking::FlockingPlugin),
        Box::new(swarmsim_transport::TransportPlugin),
    ]
}
