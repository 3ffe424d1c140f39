//! Where a result comes from: the source commit and the command line, recorded in every report.

/// The commit of the source tree this binary was built from (`git rev-parse HEAD` there, when it
/// runs), with `+dirty` when tracked files other than the published tables (`docs/results/`,
/// which `scripts/results.sh` rewrites as it goes) differ from it; `unknown` outside a git
/// checkout.
pub fn commit() -> String {
    let dir = env!("CARGO_MANIFEST_DIR");
    let git = |args: &[&str]| {
        std::process::Command::new("git")
            .arg("-C")
            .arg(dir)
            .args(args)
            .stderr(std::process::Stdio::null())
            .output()
            .ok()
            .filter(|o| o.status.success())
    };
    let Some(head) = git(&["rev-parse", "HEAD"]) else {
        return "unknown".into();
    };
    let head = String::from_utf8_lossy(&head.stdout).trim().to_string();
    let dirty = git(&[
        "status",
        "--porcelain",
        "--untracked-files=no",
        "--",
        ".",
        ":(exclude)docs/results",
    ])
    .is_some_and(|o| !o.stdout.is_empty());
    if dirty {
        format!("{head}+dirty")
    } else {
        head
    }
}

/// This process's command line, each argument quoted as a POSIX shell needs, the program as
/// `tmtechs`.
pub fn command_line() -> String {
    let mut words = vec!["tmtechs".to_string()];
    words.extend(std::env::args().skip(1).map(|a| shell_quote(&a)));
    words.join(" ")
}

/// `word` as a shell reads it back: unchanged when it holds only safe characters, else in single
/// quotes.
pub fn shell_quote(word: &str) -> String {
    let safe = |c: char| c.is_ascii_alphanumeric() || "-_./=,:+@%".contains(c);
    if !word.is_empty() && word.chars().all(safe) {
        word.to_string()
    } else {
        format!("'{}'", word.replace('\'', r"'\''"))
    }
}

/// Today's date in UTC, `YYYY-MM-DD`.
pub fn date_utc() -> String {
    let seconds = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    civil_date(seconds / 86_400)
}

/// The proleptic Gregorian date of a day counted from 1970-01-01 (Howard Hinnant's
/// `civil_from_days`).
fn civil_date(days: u64) -> String {
    let z = days as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!("{year:04}-{month:02}-{day:02}")
}

/// One line naming where a result comes from, for the head of a generated report.
pub fn stamp(device: &str, driver: &str) -> String {
    format!(
        "Made by `{}` at commit {} on {}, driver {}, {} (UTC).",
        command_line(),
        commit(),
        device,
        driver,
        date_utc()
    )
}

#[cfg(test)]
mod tests {
    use super::{civil_date, shell_quote};

    #[test]
    fn civil_dates_of_known_days() {
        assert_eq!(civil_date(0), "1970-01-01");
        assert_eq!(civil_date(11_016), "2000-02-29");
        assert_eq!(civil_date(20_809), "2026-12-22");
    }

    #[test]
    fn quotes_only_what_the_shell_would_split() {
        assert_eq!(
            shell_quote("material.height_scale=0.08"),
            "material.height_scale=0.08"
        );
        assert_eq!(shell_quote("a b"), "'a b'");
        assert_eq!(shell_quote("it's"), r"'it'\''s'");
        assert_eq!(shell_quote(""), "''");
    }
}
