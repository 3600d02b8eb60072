//! Minimal argument parsing: positionals, `--flag`, `--key value`, `-o value`.

use crate::error::{Error, Result};

pub struct Args {
    positional: Vec<String>,
    named: Vec<(String, Option<String>)>,
}

/// Options that take a value.
const VALUED: &[&str] = &[
    "max-addends",
    "state",
    "from",
    "lang",
    "outputs",
    "o",
    "develop",
    "active",
    "snap-angles",
    "frames",
];

impl Args {
    pub fn parse(argv: &[String]) -> Result<Args> {
        let mut a = Args {
            positional: Vec::new(),
            named: Vec::new(),
        };
        let mut it = argv.iter();
        while let Some(s) = it.next() {
            if let Some(name) = s
                .strip_prefix("--")
                .or_else(|| s.strip_prefix('-').filter(|n| *n == "o"))
            {
                let (name, inline) = match name.split_once('=') {
                    Some((n, v)) => (n.to_string(), Some(v.to_string())),
                    None => (name.to_string(), None),
                };
                if VALUED.contains(&name.as_str()) {
                    let v = match inline {
                        Some(v) => v,
                        None => it
                            .next()
                            .cloned()
                            .ok_or_else(|| Error::Argument(format!("--{name} needs a value")))?,
                    };
                    a.named.push((name, Some(v)));
                } else if [
                    "symbolic",
                    "json",
                    "no-mimic",
                    "base-params",
                    "internal-parameters",
                ]
                .contains(&name.as_str())
                {
                    a.named.push((name, None));
                } else {
                    return Err(Error::Argument(format!("unknown option {s}")));
                }
            } else {
                a.positional.push(s.clone());
            }
        }
        Ok(a)
    }

    pub fn positional(&self, i: usize) -> Option<&str> {
        self.positional.get(i).map(String::as_str)
    }

    pub fn flag(&self, name: &str) -> bool {
        self.named.iter().any(|(n, _)| n == name)
    }

    pub fn value(&self, name: &str) -> Option<&str> {
        self.named
            .iter()
            .rev()
            .find(|(n, _)| n == name)
            .and_then(|(_, v)| v.as_deref())
    }
}
