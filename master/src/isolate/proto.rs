//! The messages between the master and a child: a request is a batch of calls (the calls
//! that return nothing, the `fmi2Set*`, wait in the batch for the next call that returns
//! something), a reply is the log records the child's calls produced, then the result of the
//! batch (the last call's values, or the first error, after which the rest is not called).
//! Little-endian, no framing beyond lengths: both ends are the same binary.

use crate::error::Error;
use fmi2_abi::Fmi2Status;

/// Declares [`Op`] from one list: each call and the FMI function it is (named when the child
/// dies in it). Discriminants start at 1: 0 in the shared region means "no call".
macro_rules! ops {
    ($first:ident => $first_fn:literal, $($op:ident => $f:literal,)*) => {
        /// The calls, one per [`crate::Instance`] method the child answers.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        #[repr(u8)]
        pub(crate) enum Op {
            $first = 1,
            $($op,)*
        }

        impl Op {
            const ALL: &'static [Op] = &[Op::$first, $(Op::$op,)*];

            pub fn from_u8(b: u8) -> Option<Op> {
                Self::ALL.get((b as usize).wrapping_sub(1)).copied()
            }

            /// The FMI function the call is (named when the child dies in it).
            pub fn function(self) -> &'static str {
                match self {
                    Op::$first => $first_fn,
                    $(Op::$op => $f,)*
                }
            }
        }
    };
}

ops! {
    SetupExperiment => "fmi2SetupExperiment",
    EnterInit => "fmi2EnterInitializationMode",
    ExitInit => "fmi2ExitInitializationMode",
    GetReal => "fmi2GetReal",
    SetReal => "fmi2SetReal",
    GetInteger => "fmi2GetInteger",
    SetInteger => "fmi2SetInteger",
    GetBoolean => "fmi2GetBoolean",
    SetBoolean => "fmi2SetBoolean",
    GetString => "fmi2GetString",
    SetString => "fmi2SetString",
    DoStep => "fmi2DoStep",
    Terminate => "fmi2Terminate",
    Reset => "fmi2Reset",
    GetState => "fmi2GetFMUstate",
    SetState => "fmi2SetFMUstate",
    FreeState => "fmi2FreeFMUstate",
    Serialize => "fmi2SerializeFMUstate",
    Deserialize => "fmi2DeSerializeFMUstate",
    SaveBytes => "fmi2GetFMUstate",
    RestoreBytes => "fmi2SetFMUstate",
    SetTime => "fmi2DoStep",
    Free => "fmi2FreeInstance",
    RecordEvents => "fmi2DoStep",
    TakeEventRows => "fmi2DoStep",
}

/// The `&'static` name of an FMI function the child reported (errors keep `&'static str`).
pub(super) fn static_function(name: &str) -> &'static str {
    use fmi2_abi::fmi3::names;
    const FMI2: &[&str] = &[
        "fmi2Instantiate",
        "fmi2SetDebugLogging",
        "fmi2SetupExperiment",
        "fmi2EnterInitializationMode",
        "fmi2ExitInitializationMode",
        "fmi2GetReal",
        "fmi2SetReal",
        "fmi2GetInteger",
        "fmi2SetInteger",
        "fmi2GetBoolean",
        "fmi2SetBoolean",
        "fmi2GetString",
        "fmi2SetString",
        "fmi2DoStep",
        "fmi2Terminate",
        "fmi2Reset",
        "fmi2GetFMUstate",
        "fmi2SetFMUstate",
        "fmi2FreeFMUstate",
        "fmi2SerializedFMUstateSize",
        "fmi2SerializeFMUstate",
        "fmi2DeSerializeFMUstate",
        "fmi2FreeInstance",
    ];
    [
        FMI2,
        crate::import::Fmi2MeFunctions::NAMES,
        &["fmi2GetDirectionalDerivative"],
        names::CO_SIMULATION,
        names::FMU_STATE,
        names::SERIALIZE_FMU_STATE,
    ]
    .into_iter()
    .flatten()
    .find(|n| **n == name)
    .copied()
    .unwrap_or("an FMI function")
}

/// Appends values to a message.
#[derive(Default)]
pub(super) struct Writer {
    pub buf: Vec<u8>,
}

impl Writer {
    pub fn u8(&mut self, x: u8) {
        self.buf.push(x);
    }
    pub fn u32(&mut self, x: u32) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    pub fn u64(&mut self, x: u64) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    pub fn f64(&mut self, x: f64) {
        self.u64(x.to_bits());
    }
    pub fn opt_f64(&mut self, x: Option<f64>) {
        self.u8(x.is_some() as u8);
        self.f64(x.unwrap_or(0.0));
    }
    pub fn bytes(&mut self, b: &[u8]) {
        self.u64(b.len() as u64);
        self.buf.extend_from_slice(b);
    }
    pub fn str(&mut self, s: &str) {
        self.bytes(s.as_bytes());
    }
    pub fn u32s(&mut self, v: &[u32]) {
        self.u64(v.len() as u64);
        for x in v {
            self.u32(*x);
        }
    }
    pub fn i32s(&mut self, v: &[i32]) {
        self.u64(v.len() as u64);
        for x in v {
            self.u32(*x as u32);
        }
    }
    /// Integers as 16 little-endian bytes each (the master's integer type: every FMI 3.0
    /// integer type crosses whole).
    pub fn i128s(&mut self, v: &[i128]) {
        self.u64(v.len() as u64);
        for x in v {
            self.buf.extend_from_slice(&x.to_le_bytes());
        }
    }
    pub fn f64s(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        for x in v {
            self.f64(*x);
        }
    }
    pub fn strs<S: AsRef<str>>(&mut self, v: &[S]) {
        self.u64(v.len() as u64);
        for s in v {
            self.str(s.as_ref());
        }
    }

    /// An error of the child's instance, rebuilt by [`Reader::error`].
    pub fn error(&mut self, e: &Error) {
        match e {
            Error::Fmi {
                function,
                time,
                status,
                messages,
                ..
            } => {
                self.u8(0);
                self.str(function);
                self.f64(*time);
                self.u8(*status as u8);
                self.strs(messages);
            }
            Error::Terminated {
                time, messages, by, ..
            } => {
                self.u8(1);
                self.u8(*by as u8);
                self.f64(*time);
                self.strs(messages);
            }
            e => {
                self.u8(2);
                self.str(&e.to_string());
            }
        }
    }
}

/// Reads values from a message; a short or malformed message reads as zeros and empties
/// (`ok` turns false), which the caller reports.
pub(super) struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
    pub ok: bool,
}

impl<'a> Reader<'a> {
    pub fn new(buf: &'a [u8]) -> Reader<'a> {
        Reader {
            buf,
            pos: 0,
            ok: true,
        }
    }
    fn take(&mut self, n: usize) -> &'a [u8] {
        if self.pos + n > self.buf.len() {
            self.ok = false;
            self.pos = self.buf.len();
            return &[];
        }
        let s = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        s
    }
    pub fn u8(&mut self) -> u8 {
        self.take(1).first().copied().unwrap_or(0)
    }
    pub fn u32(&mut self) -> u32 {
        self.take(4).try_into().map(u32::from_le_bytes).unwrap_or(0)
    }
    pub fn u64(&mut self) -> u64 {
        self.take(8).try_into().map(u64::from_le_bytes).unwrap_or(0)
    }
    pub fn f64(&mut self) -> f64 {
        f64::from_bits(self.u64())
    }
    pub fn opt_f64(&mut self) -> Option<f64> {
        let some = self.u8() != 0;
        let x = self.f64();
        some.then_some(x)
    }
    fn len(&mut self, elem: usize) -> usize {
        let n = self.u64() as usize;
        if n.saturating_mul(elem) > self.buf.len() - self.pos {
            self.ok = false;
            self.pos = self.buf.len();
            return 0;
        }
        n
    }
    pub fn bytes(&mut self) -> &'a [u8] {
        let n = self.len(1);
        self.take(n)
    }
    pub fn str(&mut self) -> String {
        String::from_utf8_lossy(self.bytes()).into_owned()
    }
    pub fn u32s(&mut self) -> Vec<u32> {
        let n = self.len(4);
        (0..n).map(|_| self.u32()).collect()
    }
    pub fn i32s_into(&mut self, out: &mut [i32]) {
        let n = self.len(4);
        if n != out.len() {
            self.ok = false;
        }
        for x in out.iter_mut().take(n) {
            *x = self.u32() as i32;
        }
    }
    pub fn i32s(&mut self) -> Vec<i32> {
        let n = self.len(4);
        (0..n).map(|_| self.u32() as i32).collect()
    }
    fn i128(&mut self) -> i128 {
        let b = self.take(16);
        let mut a = [0u8; 16];
        if b.len() == 16 {
            a.copy_from_slice(b);
        }
        i128::from_le_bytes(a)
    }
    pub fn i128s_into(&mut self, out: &mut [i128]) {
        let n = self.len(16);
        if n != out.len() {
            self.ok = false;
        }
        for x in out.iter_mut().take(n) {
            *x = self.i128();
        }
    }
    pub fn i128s(&mut self) -> Vec<i128> {
        let n = self.len(16);
        (0..n).map(|_| self.i128()).collect()
    }
    /// Appends a list of i128 to `v`; returns its length.
    pub fn i128s_extend(&mut self, v: &mut Vec<i128>) -> usize {
        let n = self.len(16);
        v.extend((0..n).map(|_| self.i128()));
        n
    }
    pub fn f64s_into(&mut self, out: &mut [f64]) {
        let n = self.len(8);
        if n != out.len() {
            self.ok = false;
        }
        for x in out.iter_mut().take(n) {
            *x = self.f64();
        }
    }
    /// Appends a list of f64 to `v`; returns its length.
    pub fn f64s_extend(&mut self, v: &mut Vec<f64>) -> usize {
        let n = self.len(8);
        v.extend((0..n).map(|_| self.f64()));
        n
    }
    /// Appends a list of i32 to `v` (widened); returns its length.
    pub fn i32s_extend(&mut self, v: &mut Vec<i128>) -> usize {
        let n = self.len(4);
        v.extend((0..n).map(|_| i128::from(self.u32() as i32)));
        n
    }
    pub fn f64s(&mut self) -> Vec<f64> {
        let n = self.len(8);
        (0..n).map(|_| self.f64()).collect()
    }
    pub fn strs(&mut self) -> Vec<String> {
        let n = self.len(8);
        (0..n).map(|_| self.str()).collect()
    }

    /// An error written by [`Writer::error`], for `instance`.
    pub fn error(&mut self, instance: &str) -> Error {
        match self.u8() {
            0 => {
                let function = static_function(&self.str());
                let time = self.f64();
                let status = Fmi2Status::from_raw(self.u8() as i32).unwrap_or(Fmi2Status::Fatal);
                Error::Fmi {
                    instance: instance.to_string(),
                    function,
                    time,
                    status,
                    messages: self.strs(),
                }
            }
            1 => Error::Terminated {
                instance: instance.to_string(),
                by: crate::error::TerminatedBy::from_u8(self.u8()),
                time: self.f64(),
                messages: self.strs(),
            },
            _ => Error::system(self.str()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Op;

    #[test]
    fn every_call_survives_its_byte_and_zero_is_no_call() {
        for &op in Op::ALL {
            assert_eq!(Op::from_u8(op as u8), Some(op));
            assert!(op.function().starts_with("fmi2"));
        }
        assert_eq!(Op::from_u8(0), None);
        assert_eq!(Op::from_u8(Op::ALL.len() as u8 + 1), None);
    }
}
