//! Refusing an output file that is one of the command's own inputs (`sweep plan --slurm
//! campaign.toml`, `test --junit s.toml`): writing it would destroy what the output is
//! made from.

use std::os::unix::fs::MetadataExt;
use std::path::Path;

/// An error when `output` (given with `flag`) is the same file as one of `inputs`,
/// however either path is written (a link, `..`); a file that does not exist yet is no
/// input.
pub fn refuse_input_as_output<'a>(
    flag: &str,
    output: &Path,
    inputs: impl IntoIterator<Item = &'a Path>,
) -> Result<(), String> {
    let Ok(written) = std::fs::metadata(output) else {
        return Ok(());
    };
    for input in inputs {
        if std::fs::metadata(input)
            .is_ok_and(|read| read.dev() == written.dev() && read.ino() == written.ino())
        {
            return Err(format!(
                "{flag} {} is {}, an input of this command: writing it would destroy the input; name another file",
                output.display(),
                input.display()
            ));
        }
    }
    Ok(())
}
