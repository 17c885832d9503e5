//! `--shard I/N`: the runs whose index is I mod N, from the flag or Slurm's array
//! variables.

use super::campaign_error::CampaignError;

/// Shard `index` of `count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// Which shard, from 0.
    pub index: u64,
    /// How many shards.
    pub count: u64,
}

impl Shard {
    /// Parses `I/N` with `0 <= I < N`.
    pub fn parse(text: &str) -> Result<Self, CampaignError> {
        let bad = |why: &str| CampaignError::Argument(format!("--shard {text}: {why}"));
        let (i, n) = text
            .split_once('/')
            .ok_or_else(|| bad("expected I/N, e.g. 0/4"))?;
        let index: u64 = i
            .trim()
            .parse()
            .map_err(|_| bad("I must be a whole number"))?;
        let count: u64 = n
            .trim()
            .parse()
            .map_err(|_| bad("N must be a whole number"))?;
        Self::new(index, count).map_err(|why| bad(&why))
    }

    fn new(index: u64, count: u64) -> Result<Self, String> {
        if count == 0 {
            return Err("N must be at least 1".into());
        }
        if index >= count {
            return Err(format!(
                "I must be below N: shards are numbered 0 to {}",
                count - 1
            ));
        }
        Ok(Self { index, count })
    }

    /// The shard of a Slurm array task, from `SLURM_ARRAY_TASK_ID`,
    /// `SLURM_ARRAY_TASK_COUNT` and `SLURM_ARRAY_TASK_MIN` (0 when unset), read through
    /// `var`; `None` outside an array job.
    pub fn from_slurm(var: impl Fn(&str) -> Option<String>) -> Result<Option<Self>, CampaignError> {
        let (Some(id), Some(count)) = (var("SLURM_ARRAY_TASK_ID"), var("SLURM_ARRAY_TASK_COUNT"))
        else {
            return Ok(None);
        };
        let number = |name: &str, text: &str| {
            text.trim().parse::<u64>().map_err(|_| {
                CampaignError::Argument(format!("{name} = {text}: not a whole number"))
            })
        };
        let id = number("SLURM_ARRAY_TASK_ID", &id)?;
        let count = number("SLURM_ARRAY_TASK_COUNT", &count)?;
        let min = match var("SLURM_ARRAY_TASK_MIN") {
            Some(m) => number("SLURM_ARRAY_TASK_MIN", &m)?,
            None => 0,
        };
        let index = id.checked_sub(min).ok_or_else(|| {
            CampaignError::Argument(format!(
                "SLURM_ARRAY_TASK_ID = {id} is below SLURM_ARRAY_TASK_MIN = {min}"
            ))
        })?;
        Self::new(index, count).map(Some).map_err(|why| {
            CampaignError::Argument(format!(
                "Slurm array task {id} (min {min}) of {count}: {why}; the array must be contiguous"
            ))
        })
    }

    /// Whether run `index` belongs to this shard.
    pub fn contains(&self, index: u64) -> bool {
        index % self.count == self.index
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_rejects() {
        assert_eq!(
            Shard::parse("1/3").expect("valid"),
            Shard { index: 1, count: 3 }
        );
        let e = Shard::parse("3/2").expect_err("I >= N").to_string();
        assert!(e.contains("--shard 3/2: I must be below N"), "{e}");
        assert!(Shard::parse("0/0").is_err());
        assert!(Shard::parse("x").is_err());
    }

    #[test]
    fn slurm_arrays_may_start_above_zero() {
        let env = |pairs: &'static [(&'static str, &'static str)]| {
            move |k: &str| {
                pairs
                    .iter()
                    .find(|(n, _)| *n == k)
                    .map(|(_, v)| v.to_string())
            }
        };
        let s = Shard::from_slurm(env(&[
            ("SLURM_ARRAY_TASK_ID", "7"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
            ("SLURM_ARRAY_TASK_MIN", "5"),
        ]));
        assert_eq!(s.expect("valid"), Some(Shard { index: 2, count: 4 }));
        assert_eq!(Shard::from_slurm(env(&[])).expect("no array"), None);
    }
}
