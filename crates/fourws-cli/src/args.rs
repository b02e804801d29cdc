//! Hand-rolled option parsing: `--name VALUE` or `--name=VALUE`, each at most once unless
//! marked repeatable, `-h`/`--help` anywhere. Every mistake becomes one [`Failure::Usage`]
//! line that names the option and what it accepts.
//!
//! A value may start with `-` (negative numbers: `--kl -0.3`) but not with `--`, so a
//! forgotten value (`--kl --speed 20`) is reported as missing instead of being swallowed.

use crate::failure::{usage, Failure};

/// One option of a command: parsing, error messages and the help text all come from here.
#[derive(Debug, Clone)]
pub struct Flag {
    /// Help section the option is listed under.
    pub group: &'static str,
    /// `--name`.
    pub name: &'static str,
    /// Placeholder for the value in the help, e.g. `K`.
    pub metavar: &'static str,
    /// What the option does.
    pub help: String,
    /// What values it accepts, e.g. `a number in [-1, 1]`.
    pub allowed: String,
    /// Default, as shown in the help (empty: none).
    pub default: String,
    /// May be given more than once.
    pub repeatable: bool,
    /// Parsed (so that its message can say where it applies) but left out of the help.
    pub hidden: bool,
}

impl Flag {
    /// An option given at most once.
    pub fn new(
        group: &'static str,
        name: &'static str,
        metavar: &'static str,
        help: impl Into<String>,
    ) -> Flag {
        Flag {
            group,
            name,
            metavar,
            help: help.into(),
            allowed: String::new(),
            default: String::new(),
            repeatable: false,
            hidden: false,
        }
    }

    /// Sets what the option accepts.
    pub fn allowed(mut self, allowed: impl Into<String>) -> Flag {
        self.allowed = allowed.into();
        self
    }

    /// Sets the default shown in the help.
    pub fn default(mut self, default: impl Into<String>) -> Flag {
        self.default = default.into();
        self
    }

    /// Allows the option more than once.
    pub fn repeatable(mut self) -> Flag {
        self.repeatable = true;
        self
    }

    /// Leaves the option out of the help: it never applies to this command.
    pub fn hidden(mut self) -> Flag {
        self.hidden = true;
        self
    }
}

/// The options given to one command, in command-line order.
#[derive(Debug)]
pub struct Parsed {
    /// `-h` or `--help` was given.
    pub help: bool,
    values: Vec<(&'static str, String)>,
    flags: Vec<Flag>,
}

/// Parses `args` (everything after the command name) against `flags`.
pub fn parse(command: &'static str, args: &[String], flags: Vec<Flag>) -> Result<Parsed, Failure> {
    let mut values: Vec<(&'static str, String)> = Vec::new();
    let mut help = false;
    let mut i = 0;
    while i < args.len() {
        let arg = &args[i];
        i += 1;
        if arg == "-h" || arg == "--help" {
            help = true;
            continue;
        }
        if !arg.starts_with("--") || arg == "--" {
            return Err(usage(format!(
                "unexpected argument \"{arg}\" for fourws {command}: options start with -- (see fourws help {command})"
            )));
        }
        let (name, inline) = match arg.split_once('=') {
            Some((n, v)) => (n, Some(v.to_string())),
            None => (arg.as_str(), None),
        };
        if name == "--" {
            return Err(usage(format!(
                "\"{arg}\" has no option name before its = (see fourws help {command})"
            )));
        }
        let Some(flag) = flags.iter().find(|f| f.name == name) else {
            return Err(unknown_option(command, name, &flags));
        };
        let value = match inline {
            Some(v) => v,
            None => match args.get(i) {
                Some(v) if !v.starts_with("--") => {
                    i += 1;
                    v.clone()
                }
                _ => return Err(missing_value(command, flag)),
            },
        };
        if value.is_empty() {
            return Err(missing_value(command, flag));
        }
        if !flag.repeatable && values.iter().any(|(n, _)| *n == flag.name) {
            return Err(usage(format!("{} is given twice; give it once", flag.name)));
        }
        values.push((flag.name, value));
    }
    Ok(Parsed {
        help,
        values,
        flags,
    })
}

fn missing_value(command: &str, flag: &Flag) -> Failure {
    if flag.allowed.is_empty() {
        usage(format!(
            "{} needs a value {} (see fourws help {command})",
            flag.name, flag.metavar
        ))
    } else {
        usage(format!("{} needs a value: {}", flag.name, flag.allowed))
    }
}

fn unknown_option(command: &str, name: &str, flags: &[Flag]) -> Failure {
    // A cut-short name ("--dur") means the one option it begins, if only one does; else the
    // nearest by spelling. (Options are never taken by prefix: the hint only names it.)
    let mut starting = flags.iter().filter(|f| name.len() > 3 && f.name.starts_with(name));
    let only = match (starting.next(), starting.next()) {
        (Some(f), None) => Some((0, f.name)),
        _ => None,
    };
    let best = only.or_else(|| {
        flags
            .iter()
            .map(|f| (edit_distance(name, f.name), f.name))
            // Fewer edits than the name has letters: "--x" is not a misspelt "--kl", nor "--dt" "--set".
            .filter(|(d, _)| *d <= 2 && *d < name.trim_start_matches('-').chars().count())
            .min_by_key(|(d, _)| *d)
    });
    match best {
        Some((_, close)) => usage(format!(
            "unknown option {name} for fourws {command}; did you mean {close}? (see fourws help {command})"
        )),
        None => usage(format!("unknown option {name} for fourws {command} (see fourws help {command})")),
    }
}

/// Levenshtein distance, for "did you mean" hints.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let cost = usize::from(ca != *cb);
            cur[j + 1] = (prev[j] + cost).min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

impl Parsed {
    /// The option's definition (it must be one of this command's).
    fn flag(&self, name: &str) -> Option<&Flag> {
        self.flags.iter().find(|f| f.name == name)
    }

    /// The option's definitions, for the help text.
    pub fn flags(&self) -> &[Flag] {
        &self.flags
    }

    /// The value of `name`, if given.
    pub fn text(&self, name: &str) -> Option<&str> {
        self.values
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| v.as_str())
    }

    /// Every value of a repeatable option, in order.
    pub fn all<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a str> + 'a {
        self.values
            .iter()
            .filter(move |(n, _)| *n == name)
            .map(|(_, v)| v.as_str())
    }

    /// Whether `name` was given.
    pub fn has(&self, name: &str) -> bool {
        self.text(name).is_some()
    }

    fn allowed_suffix(&self, name: &str) -> String {
        match self.flag(name) {
            Some(f) if !f.allowed.is_empty() => format!(" (allowed: {})", f.allowed),
            _ => String::new(),
        }
    }

    /// A finite number, if given. Range checks are the model's (see [`Parsed::out_of_range`]).
    pub fn number(&self, name: &str) -> Result<Option<f64>, Failure> {
        let Some(text) = self.text(name) else {
            return Ok(None);
        };
        match crate::numfmt::parse(text) {
            Ok(x) if x.is_finite() => Ok(Some(x)),
            Ok(_) => Err(usage(format!(
                "{name} {text} is not a finite number{}",
                self.allowed_suffix(name)
            ))),
            Err(_) => Err(usage(format!(
                "{name} {text} is not a number{}",
                self.allowed_suffix(name)
            ))),
        }
    }

    /// A finite number, or `default` when not given.
    pub fn number_or(&self, name: &str, default: f64) -> Result<f64, Failure> {
        Ok(self.number(name)?.unwrap_or(default))
    }

    /// A finite number that must lie in `[min, max]`.
    pub fn number_in(&self, name: &str, min: f64, max: f64) -> Result<Option<f64>, Failure> {
        match self.number(name)? {
            Some(x) if !(min..=max).contains(&x) => Err(self.out_of_range(name, min, max)),
            other => Ok(other),
        }
    }

    /// A whole number ≥ 1, if given.
    pub fn count(&self, name: &str) -> Result<Option<usize>, Failure> {
        let Some(text) = self.text(name) else {
            return Ok(None);
        };
        let digits = text.trim();
        match digits.parse::<usize>() {
            Ok(n) if n >= 1 => Ok(Some(n)),
            // More than any run has samples: keep only the first, as any count past the last would.
            Err(e) if *e.kind() == std::num::IntErrorKind::PosOverflow => Ok(Some(usize::MAX)),
            _ => Err(usage(format!("{name} {text} is not a whole number ≥ 1"))),
        }
    }

    /// One of `options` (by name), if given.
    pub fn choice<T: Copy>(&self, name: &str, options: &[(&str, T)]) -> Result<Option<T>, Failure> {
        let Some(text) = self.text(name) else {
            return Ok(None);
        };
        match options.iter().find(|(n, _)| *n == text) {
            Some((_, v)) => Ok(Some(*v)),
            None => {
                let names: Vec<&str> = options.iter().map(|(n, _)| *n).collect();
                Err(usage(format!(
                    "{name} {text} is not one of: {}",
                    names.join(", ")
                )))
            }
        }
    }

    /// The message for a value of `name` outside `[min, max]`, quoting the value as typed.
    pub fn out_of_range(&self, name: &str, min: f64, max: f64) -> Failure {
        let text = self.text(name).unwrap_or("(default)");
        usage(format!(
            "{name} {text} is outside the allowed range {}",
            crate::numfmt::range(min, max)
        ))
    }

    /// Fails if `name` was given although it only applies to `context` (e.g. `--mode throttle`).
    pub fn only_with(&self, name: &str, applies: bool, context: &str) -> Result<(), Failure> {
        if self.has(name) && !applies {
            Err(usage(format!("{name} applies only to {context}")))
        } else {
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flags() -> Vec<Flag> {
        vec![
            Flag::new("g", "--kl", "K", "ratio").allowed("a number in [-1, 1]"),
            Flag::new("g", "--set", "N=V", "set").repeatable(),
            Flag::new("g", "--speed", "U", "speed"),
            Flag::new("g", "--dt", "DT", "step"),
        ]
    }

    fn args(a: &[&str]) -> Vec<String> {
        a.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn values_and_negative_numbers() {
        let p = parse(
            "x",
            &args(&["--kl", "-0.3", "--set=a=1", "--set", "b=2"]),
            flags(),
        )
        .unwrap();
        assert_eq!(p.number("--kl").unwrap(), Some(-0.3));
        assert_eq!(p.all("--set").collect::<Vec<_>>(), ["a=1", "b=2"]);
    }

    #[test]
    fn mistakes_name_the_option() {
        let msg = |a: &[&str]| match parse("x", &args(a), flags()) {
            Err(Failure::Usage(m)) => m,
            other => panic!("{other:?}"),
        };
        assert!(msg(&["--kl"]).starts_with("--kl needs a value"));
        assert!(msg(&["--kl", "--set", "a=1"]).starts_with("--kl needs a value"));
        assert!(msg(&["--kx", "1"]).contains("did you mean --kl?"));
        // A cut-short name is hinted at the option it begins (it was "--dt" for "--dur").
        assert!(msg(&["--spe", "1"]).contains("did you mean --speed?"), "{}", msg(&["--spe", "1"]));
        assert!(msg(&["--kl", "1", "--kl", "2"]).contains("given twice"));
        // Regression: "--=3" was an unknown option "--", "did you mean --kl?" (2 edits from nothing).
        assert_eq!(msg(&["--=3"]), "\"--=3\" has no option name before its = (see fourws help x)");
        assert!(!msg(&["--x", "1"]).contains("did you mean"), "{}", msg(&["--x", "1"]));
        assert!(msg(&["--st", "1"]).contains("did you mean --set?"), "{}", msg(&["--st", "1"]));
        assert!(msg(&["stray"]).contains("unexpected argument"));
        let p = parse("x", &args(&["--kl", "nan"]), flags()).unwrap();
        assert!(
            matches!(p.number("--kl"), Err(Failure::Usage(m)) if m.contains("not a finite number"))
        );
    }
}
