//! A JSON object keyed by block name ([`BlockKind::as_str`]), one entry per block the
//! result carries and in its order: `{ "longitudinal": …, "lateral": … }` for the single
//! tether's x–z mirror plane, `{ "full": … }` for a trim without symmetry. It replaces the
//! fixed `longitudinal`/`lateral` fields with the same bytes for the single tether, so the
//! report formats do not change. Read back in file order; a key that names no block is
//! an error (serde's unknown-variant error, with the key).

use std::fmt;
use std::marker::PhantomData;

use serde::de::{MapAccess, Visitor};
use serde::ser::SerializeMap;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::linearize::BlockKind;

/// One value per block, in the blocks' order.
#[derive(Debug, Clone, PartialEq)]
pub struct BlockMap<T>(pub Vec<(BlockKind, T)>);

impl<T> BlockMap<T> {
    /// The map of `f` over `blocks`, in their order.
    pub fn of<'b, B>(blocks: &'b [B], kind: impl Fn(&B) -> BlockKind, f: impl Fn(&'b B) -> T) -> Self {
        Self(blocks.iter().map(|b| (kind(b), f(b))).collect())
    }

    /// The blocks, in order.
    pub fn kinds(&self) -> impl Iterator<Item = BlockKind> + '_ {
        self.0.iter().map(|(k, _)| *k)
    }

    /// The value of block `kind`.
    pub fn get(&self, kind: BlockKind) -> Option<&T> {
        self.0.iter().find(|(k, _)| *k == kind).map(|(_, v)| v)
    }
}

impl<T: Serialize> Serialize for BlockMap<T> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for (kind, value) in &self.0 {
            map.serialize_entry(kind.as_str(), value)?;
        }
        map.end()
    }
}

impl<'de, T: Deserialize<'de>> Deserialize<'de> for BlockMap<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct InOrder<T>(PhantomData<T>);
        impl<'de, T: Deserialize<'de>> Visitor<'de> for InOrder<T> {
            type Value = BlockMap<T>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("an object keyed by block name (longitudinal, lateral, full)")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut access: A) -> Result<Self::Value, A::Error> {
                let mut entries = vec![];
                while let Some(entry) = access.next_entry::<BlockKind, T>()? {
                    entries.push(entry);
                }
                Ok(BlockMap(entries))
            }
        }
        deserializer.deserialize_map(InOrder(PhantomData))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_in_block_order_and_back() {
        let m = BlockMap(vec![(BlockKind::Longitudinal, 1), (BlockKind::Lateral, 2)]);
        let text = serde_json::to_string(&m).unwrap();
        assert_eq!(text, r#"{"longitudinal":1,"lateral":2}"#);
        assert_eq!(serde_json::from_str::<BlockMap<i32>>(&text).unwrap(), m);
        assert_eq!(
            serde_json::to_string(&BlockMap(vec![(BlockKind::Full, 3)])).unwrap(),
            r#"{"full":3}"#
        );
        assert!(serde_json::from_str::<BlockMap<i32>>(r#"{"sideways":1}"#).is_err());
    }
}
