//! Expectations: `[expect]` conditions on a run's summary, their evaluation, `--bless`,
//! and the JUnit report of `swarmsim test`.

mod bless;
mod expectation;
mod junit_report;
mod scenario_test;

pub use crate::model::MeasuredValue;
pub use crate::model::{Condition, ExactValue};
pub use crate::model::{Expectation, ExpectationOutcome};
pub use crate::model::{SummaryKeys, core_summary_keys, is_testable};
pub use bless::{BlessError, BlessedFile, bless_source};
pub use expectation::{evaluate, evaluate_summary};
pub use junit_report::junit_xml;
pub use scenario_test::{ScenarioTest, TestOutcome, file_stem, load_for_test};
