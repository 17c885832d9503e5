//! Expectations: `[expect]` conditions on a run's summary, their evaluation, `--bless`,
//! and the JUnit report of `swarmsim test`.

mod bless;
mod condition;
mod expectation;
mod junit_report;
mod measured_value;
mod scenario_test;
mod summary_keys;

pub use bless::{BlessError, BlessedFile, bless_source};
pub use condition::{Condition, ExactValue};
pub use expectation::{Expectation, ExpectationOutcome, evaluate, evaluate_summary};
pub use junit_report::junit_xml;
pub use measured_value::MeasuredValue;
pub use scenario_test::{ScenarioTest, TestOutcome, file_stem, load_for_test};
pub use summary_keys::{SummaryKeys, core_summary_keys, is_testable};
