//! Plain data: a JS argument copied into Rust ([`super::read`]) before any Rust code looks at
//! it, and a serde `Deserializer` over that copy, so that deserialising into the binding's types
//! never calls back into JavaScript (no getter, Proxy trap or `toString` can run, let alone throw,
//! while Rust frames are on the stack).

use serde::de::{
    self, DeserializeSeed, Deserializer, Expected, MapAccess, SeqAccess, Unexpected, Visitor,
};
use std::fmt;

/// A JS value as data: what JSON has, plus `undefined` and the kinds no input may be.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Plain {
    Undefined,
    Null,
    Bool(bool),
    Number(f64),
    String(String),
    Array(Vec<Plain>),
    /// Own enumerable string keys in order (properties whose value is `undefined` are left out,
    /// as `JSON.stringify` does).
    Object(Vec<(String, Plain)>),
    /// A symbol, a bigint, a function, a `DataView`: never a valid input.
    Other(&'static str),
}

impl Plain {
    /// The keys of an object (none for anything else): which fields the caller gave.
    pub(crate) fn keys(&self) -> Vec<String> {
        match self {
            Plain::Object(o) => o.iter().map(|(k, _)| k.clone()).collect(),
            _ => Vec::new(),
        }
    }

    fn unexpected(&self) -> Unexpected<'_> {
        match self {
            Plain::Undefined | Plain::Null => Unexpected::Unit,
            Plain::Bool(b) => Unexpected::Bool(*b),
            Plain::Number(x) => Unexpected::Float(*x),
            Plain::String(s) => Unexpected::Str(s),
            Plain::Array(_) => Unexpected::Seq,
            Plain::Object(_) => Unexpected::Map,
            Plain::Other(kind) => Unexpected::Other(kind),
        }
    }
}

/// A deserialisation error (serde_path_to_error adds the field path).
#[derive(Debug)]
pub(crate) struct PlainError(pub String);

impl fmt::Display for PlainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for PlainError {}

impl de::Error for PlainError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        PlainError(msg.to_string())
    }

    fn unknown_field(field: &str, expected: &'static [&'static str]) -> Self {
        let _ = field; // the path ends with it
        PlainError(format!(
            "unknown field, expected one of {}",
            expected.join(", ")
        ))
    }

    // JS words for JS values: "number 1.5", "null or undefined", "array", "object".
    fn invalid_type(unexp: Unexpected<'_>, exp: &dyn Expected) -> Self {
        let got = match unexp {
            Unexpected::Float(x) => format!("number {x}"),
            Unexpected::Unit => "null or undefined".into(),
            Unexpected::Str(s) => format!("string {}", super::read::quoted(s)),
            Unexpected::Seq => "array".into(),
            Unexpected::Map => "object".into(),
            Unexpected::Bool(b) => format!("boolean {b}"),
            other => other.to_string(),
        };
        let exp = match exp.to_string().as_str() {
            "f64" => "a number".to_string(),
            "usize" | "u8" | "u16" | "u32" | "u64" => "a whole number".to_string(),
            other => other.to_string(),
        };
        PlainError(format!("invalid type: {got}, expected {exp}"))
    }
}

struct Seq<'a>(std::slice::Iter<'a, Plain>);

impl<'de> SeqAccess<'de> for Seq<'de> {
    type Error = PlainError;
    fn next_element_seed<T: DeserializeSeed<'de>>(
        &mut self,
        seed: T,
    ) -> Result<Option<T::Value>, PlainError> {
        self.0.next().map(|v| seed.deserialize(v)).transpose()
    }
    fn size_hint(&self) -> Option<usize> {
        Some(self.0.len())
    }
}

struct Map<'a> {
    entries: std::slice::Iter<'a, (String, Plain)>,
    value: Option<&'a Plain>,
}

impl<'de> MapAccess<'de> for Map<'de> {
    type Error = PlainError;
    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, PlainError> {
        match self.entries.next() {
            Some((k, v)) => {
                self.value = Some(v);
                seed.deserialize(de::value::BorrowedStrDeserializer::new(k))
                    .map(Some)
            }
            None => Ok(None),
        }
    }
    fn next_value_seed<V: DeserializeSeed<'de>>(
        &mut self,
        seed: V,
    ) -> Result<V::Value, PlainError> {
        match self.value.take() {
            Some(v) => seed.deserialize(v),
            None => Err(de::Error::custom("a value without its key")),
        }
    }
    fn size_hint(&self) -> Option<usize> {
        Some(self.entries.len())
    }
}

// An integer field takes a whole number in `[lo, hi]`; any other number is refused with that
// reason (what is not a number is refused as the wrong type).
macro_rules! integer {
    ($($name:ident => $visit:ident: $t:ty, $lo:expr, $hi:expr);*) => {$(
        fn $name<V: Visitor<'de>>(self, v: V) -> Result<V::Value, PlainError> {
            match *self {
                Plain::Number(x) if x.fract() == 0.0 && x >= $lo as f64 && x <= $hi as f64 => {
                    v.$visit(x as $t)
                }
                Plain::Number(x) => Err(PlainError(format!(
                    "must be a whole number in [{}, {}], got {x}",
                    $lo, $hi
                ))),
                _ => self.deserialize_any(v),
            }
        }
    )*};
}

impl<'de> Deserializer<'de> for &'de Plain {
    type Error = PlainError;

    fn deserialize_any<V: Visitor<'de>>(self, v: V) -> Result<V::Value, PlainError> {
        match self {
            Plain::Undefined | Plain::Null => v.visit_unit(),
            Plain::Bool(b) => v.visit_bool(*b),
            Plain::Number(x) => v.visit_f64(*x),
            Plain::String(s) => v.visit_borrowed_str(s),
            Plain::Array(a) => v.visit_seq(Seq(a.iter())),
            Plain::Object(o) => v.visit_map(Map {
                entries: o.iter(),
                value: None,
            }),
            Plain::Other(_) => Err(de::Error::invalid_type(self.unexpected(), &v)),
        }
    }

    fn deserialize_option<V: Visitor<'de>>(self, v: V) -> Result<V::Value, PlainError> {
        match self {
            Plain::Undefined | Plain::Null => v.visit_none(),
            _ => v.visit_some(self),
        }
    }

    fn deserialize_newtype_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        v: V,
    ) -> Result<V::Value, PlainError> {
        v.visit_newtype_struct(self)
    }

    // A struct is an object only (serde would read an array as the fields in order).
    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _fields: &'static [&'static str],
        v: V,
    ) -> Result<V::Value, PlainError> {
        match self {
            Plain::Object(_) => self.deserialize_any(v),
            _ => Err(de::Error::invalid_type(self.unexpected(), &"an object")),
        }
    }

    fn deserialize_seq<V: Visitor<'de>>(self, v: V) -> Result<V::Value, PlainError> {
        match self {
            Plain::Array(_) => self.deserialize_any(v),
            _ => Err(de::Error::invalid_type(self.unexpected(), &v)),
        }
    }

    // A fixed-length array (`[f64; 3]`, a `Vec3`): exactly `len` entries (serde would ignore
    // a surplus).
    fn deserialize_tuple<V: Visitor<'de>>(self, len: usize, v: V) -> Result<V::Value, PlainError> {
        match self {
            Plain::Array(a) if a.len() < len => Err(de::Error::invalid_length(
                a.len(),
                &format!("an array of {len} entries").as_str(),
            )),
            Plain::Array(a) if a.len() > len => {
                Err(PlainError(format!("needs {len} entries, got {}", a.len())))
            }
            _ => self.deserialize_seq(v),
        }
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _variants: &'static [&'static str],
        v: V,
    ) -> Result<V::Value, PlainError> {
        match self {
            Plain::String(s) => v.visit_enum(de::value::BorrowedStrDeserializer::new(s)),
            _ => Err(de::Error::invalid_type(self.unexpected(), &"a string")),
        }
    }

    // usize fields are read as u64: bounded by usize (32 bits on wasm32).
    integer!(
        deserialize_u8 => visit_u8: u8, 0, u8::MAX;
        deserialize_u16 => visit_u16: u16, 0, u16::MAX;
        deserialize_u32 => visit_u32: u32, 0, u32::MAX;
        deserialize_u64 => visit_u64: u64, 0, usize::MAX;
        deserialize_i8 => visit_i8: i8, i8::MIN, i8::MAX;
        deserialize_i16 => visit_i16: i16, i16::MIN, i16::MAX;
        deserialize_i32 => visit_i32: i32, i32::MIN, i32::MAX;
        deserialize_i64 => visit_i64: i64, i64::MIN, i64::MAX
    );

    serde::forward_to_deserialize_any! {
        bool f32 f64 char str string bytes byte_buf unit unit_struct map identifier ignored_any
        i128 u128 tuple_struct
    }
}
