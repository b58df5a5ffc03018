//! FMI Enumerations for enums defined elsewhere: a library that knows nothing of FMI keeps
//! its own enum, and the FMU adapter declares the FMI items for it once, with an exhaustive
//! mapping checked by the compiler ([`fmi_enum_codec!`](crate::fmi_enum_codec)).

use std::sync::Arc;

use crate::variables::{EnumType, Table, Value, Vars};

/// The FMI face of a foreign enum `Enum`: its enumeration type and the 1-based item values.
pub trait EnumCodec: 'static {
    type Enum: Copy + Send + Sync + 'static;
    const TYPE: &'static EnumType;
    fn to_value(e: Self::Enum) -> i32;
    fn from_value(value: i32) -> Option<Self::Enum>;
}

/// Declares a codec type for a foreign enum:
///
/// ```text
/// fmi2_slave::fmi_enum_codec! {
///     pub SwitchInitItems for hybrid::SwitchInit = "SwitchInit": "initialisation at the switch" {
///         Ott = "ott": "Ott et al.",
///         Exact = "exact": "closed form",
///     }
/// }
/// ```
/// Items get the values 1, 2, ... in order; every variant must be listed (the enum must be
/// `Copy + PartialEq`).
#[macro_export]
macro_rules! fmi_enum_codec {
    (
        $(#[$meta:meta])*
        $vis:vis $codec:ident for $enum:ty = $type_name:literal : $type_desc:literal {
            $($variant:ident = $item:literal : $item_desc:literal),+ $(,)?
        }
    ) => {
        $(#[$meta])*
        $vis struct $codec;

        impl $crate::EnumCodec for $codec {
            type Enum = $enum;
            const TYPE: &'static $crate::EnumType = &$crate::EnumType {
                name: $type_name,
                description: $type_desc,
                items: &[$(($item, $item_desc)),+],
            };
            fn to_value(e: Self::Enum) -> i32 {
                type E = $enum;
                const ALL: &[E] = &[$(E::$variant),+];
                // Exhaustive: a variant missing from the list is a compile error here.
                match e {
                    $(E::$variant)|+ => {}
                }
                ALL.iter().position(|v| *v == e).map_or(0, |i| i as i32 + 1)
            }
            fn from_value(value: i32) -> Option<Self::Enum> {
                type E = $enum;
                const ALL: &[E] = &[$(E::$variant),+];
                usize::try_from(value).ok().and_then(|v| v.checked_sub(1)).and_then(|i| ALL.get(i)).copied()
            }
        }
    };
}

impl<M: 'static> Table<M> {
    /// An Enumeration scalar backed by a foreign enum, through the codec `C`.
    pub fn enumeration_via<C: EnumCodec, F>(&mut self, vr: u32, name: &str, lens: F) -> Vars<'_, M>
    where
        F: for<'a> Fn(&'a mut M, usize) -> &'a mut C::Enum + Send + Sync + 'static,
    {
        let lens = Arc::new(lens);
        let get_lens = lens.clone();
        let value = Value::Enumeration {
            ty: C::TYPE,
            get: Arc::new(move |m, i| C::to_value(*get_lens(m, i))),
            set: Arc::new(move |m, i, v| {
                if let Some(e) = C::from_value(v) {
                    *lens(m, i) = e;
                }
            }),
        };
        self.push(vr, name, None, value)
    }
}
