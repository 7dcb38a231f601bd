//! The names of enumerated options. A library enum that users choose by name implements
//! [`Named`] through [`named!`]: its values in documentation order ([`Named::ALL`]), each
//! value's one spelling ([`Named::name`]) and help line ([`Named::help`]), and with them
//! `Display` and `FromStr`. The command line lists the values from `ALL`, Python parses with
//! `FromStr`, reports and file names print with `Display`, so no front end can spell a value
//! its own way.
//!
//! Written here rather than taken from a crate: strum derives names from the variant
//! identifiers, but several names here are not identifiers (`thesis-eq4.5`), and a
//! declarative macro with the help text beside each name needs no procedural-macro build.

use std::fmt;

/// An enum chosen by name.
pub trait Named: Copy + Sized + 'static {
    /// What the values choose, for error messages (`classifier`, `mass matrix`).
    const WHAT: &'static str;
    /// Every value, in documentation order.
    const ALL: &'static [Self];
    /// The value's one spelling.
    fn name(self) -> &'static str;
    /// One line of help.
    fn help(self) -> &'static str;
}

/// A name that is none of [`Named::ALL`]'s.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnknownName {
    /// What the values choose.
    pub what: &'static str,
    /// The name given.
    pub given: String,
    /// The names there are.
    pub names: Vec<&'static str>,
}

impl fmt::Display for UnknownName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "unknown {} `{}`; the {} values are {}",
            self.what,
            self.given,
            self.what,
            self.names.join(", ")
        )
    }
}

impl std::error::Error for UnknownName {}

/// The value of `T` named `s`.
///
/// # Errors
/// [`UnknownName`] listing every name.
pub fn parse<T: Named>(s: &str) -> Result<T, UnknownName> {
    T::ALL
        .iter()
        .copied()
        .find(|v| v.name() == s)
        .ok_or_else(|| UnknownName {
            what: T::WHAT,
            given: s.to_string(),
            names: T::ALL.iter().map(|v| v.name()).collect(),
        })
}

/// Implements [`Named`], `Display` and `FromStr` for a fieldless enum:
///
/// ```
/// #[derive(Clone, Copy, Debug, PartialEq)]
/// enum Pooling { Concat, Max }
/// spdeshape_names::named!(Pooling, "pooling" {
///     Pooling::Concat => "concat": "concatenate the codes",
///     Pooling::Max => "max": "the maximum of each atom",
/// });
/// assert_eq!("max".parse::<Pooling>().unwrap(), Pooling::Max);
/// assert_eq!(Pooling::Concat.to_string(), "concat");
/// ```
#[macro_export]
macro_rules! named {
    ($ty:ty, $what:literal { $($v:path => $name:literal : $help:literal),+ $(,)? }) => {
        impl $crate::Named for $ty {
            const WHAT: &'static str = $what;
            const ALL: &'static [Self] = &[$($v),+];
            fn name(self) -> &'static str {
                match self { $($v => $name),+ }
            }
            fn help(self) -> &'static str {
                match self { $($v => $help),+ }
            }
        }
        impl ::std::fmt::Display for $ty {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                f.write_str($crate::Named::name(*self))
            }
        }
        impl ::std::str::FromStr for $ty {
            type Err = $crate::UnknownName;
            fn from_str(s: &str) -> ::std::result::Result<Self, $crate::UnknownName> {
                $crate::parse::<$ty>(s)
            }
        }
    };
}
