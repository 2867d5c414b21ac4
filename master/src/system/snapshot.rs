//! [`Snapshot`]: the saved state of a whole system, and saving and restoring it.

use super::System;
use crate::error::{Error, Result};
use crate::import::FmuState;

/// Saved state of a whole system: every instance's FMU state, the time and the last
/// exchanged values. Serialized FMU states (when every FMU can serialize) can be restored
/// into any system built from the same description, e.g. in another thread.
#[derive(Debug, Clone)]
pub struct Snapshot {
    system_id: u64,
    /// Per component: name, GUID and structural parameters (FMI 3.0: they size the arrays
    /// whose values the FMU state holds).
    layout: Vec<Layout>,
    states: Vec<SavedState>,
    time: f64,
    steps: u64,
    origin: (f64, u64),
    real: (Vec<f64>, Vec<f64>),
    int: (Vec<i128>, Vec<i128>),
    boolean: (Vec<i32>, Vec<i32>),
}

/// A component as a snapshot knows it: name, GUID, structural parameters.
type Layout = (String, String, Vec<(u32, i128)>);

#[derive(Debug, Clone)]
enum SavedState {
    Bytes(Vec<u8>),
    /// Index into the owning system's handle table.
    Handle(usize),
}

impl Snapshot {
    /// The time the snapshot was taken at.
    pub fn time(&self) -> f64 {
        self.time
    }
    /// Macro steps done when it was taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// The Real values of the recorded/connected outputs at that time (buffer order).
    pub fn real_outputs(&self) -> &[f64] {
        &self.real.0
    }
    /// Serialized FMU state of every component (None if a component keeps it as a handle).
    pub fn serialized(&self) -> Vec<Option<&[u8]>> {
        self.states
            .iter()
            .map(|s| match s {
                SavedState::Bytes(b) => Some(b.as_slice()),
                SavedState::Handle(_) => None,
            })
            .collect()
    }
}

impl System {
    /// Saves the state of every instance, the time and the exchanged values. FMUs that can
    /// serialize their state are saved as bytes; others keep an FMU state handle that is
    /// freed when the system is dropped (or with [`System::free_snapshot`]).
    pub fn save_state(&mut self) -> Result<Snapshot> {
        let mut states = Vec::with_capacity(self.comps.len());
        for i in 0..self.comps.len() {
            let cs = &self.comps[i].inst.fmu().md.co_simulation;
            let (ser, get) = (cs.can_serialize_fmu_state, cs.can_get_and_set_fmu_state);
            let inst = &mut self.comps[i].inst;
            if ser && get {
                states.push(SavedState::Bytes(inst.save_state_bytes()?));
            } else if get {
                let st = inst.get_fmu_state()?;
                self.handles.push(Some((i, st)));
                states.push(SavedState::Handle(self.handles.len() - 1));
            } else {
                return Err(Error::system(format!(
                    "component {}: the FMU cannot save its state (canGetAndSetFMUstate is false)",
                    self.comps[i].name
                )));
            }
        }
        Ok(Snapshot {
            system_id: self.id,
            layout: self.layout(),
            states,
            time: self.time,
            steps: self.steps,
            origin: self.origin,
            real: (self.real.out_f.clone(), self.real.in_f.clone()),
            int: (self.int.out_vals.clone(), self.int.in_vals.clone()),
            boolean: (self.boolean.out_vals.clone(), self.boolean.in_vals.clone()),
        })
    }

    fn layout(&self) -> Vec<Layout> {
        self.comps
            .iter()
            .map(|c| {
                let fmu = c.inst.fmu();
                let structural = fmu.structural_values().to_vec();
                (c.name.clone(), fmu.md.guid.clone(), structural)
            })
            .collect()
    }

    /// Restores a snapshot taken by this system, or (if all its states are serialized) by
    /// another system built from the same description.
    pub fn restore_state(&mut self, s: &Snapshot) -> Result<()> {
        if s.layout != self.layout() || s.real.0.len() != self.real.out_f.len() {
            return Err(Error::system(
                "snapshot was taken from a system with other components (or other structural \
                 parameters)",
            ));
        }
        for (i, st) in s.states.iter().enumerate() {
            match st {
                SavedState::Bytes(b) => self.comps[i].inst.restore_state_bytes(b)?,
                SavedState::Handle(h) => {
                    if s.system_id != self.id {
                        return Err(Error::system(format!(
                            "component {}: its state is an FMU handle of another system",
                            self.comps[i].name
                        )));
                    }
                    let (c, st) = self.handles[*h]
                        .as_ref()
                        .ok_or_else(|| Error::system("snapshot was freed"))?;
                    debug_assert_eq!(*c, i);
                    let st: *const FmuState = st;
                    // SAFETY: the handle table is not touched while the reference lives.
                    self.comps[i].inst.set_fmu_state(unsafe { &*st })?;
                }
            }
            self.comps[i].inst.set_time(s.time);
        }
        self.time = s.time;
        self.steps = s.steps;
        self.origin = s.origin;
        self.real.out_f.clone_from(&s.real.0);
        self.real.in_f.clone_from(&s.real.1);
        self.int.out_vals.clone_from(&s.int.0);
        self.int.in_vals.clone_from(&s.int.1);
        self.boolean.out_vals.clone_from(&s.boolean.0);
        self.boolean.in_vals.clone_from(&s.boolean.1);
        Ok(())
    }

    /// Frees the FMU state handles of a snapshot early (serialized snapshots need nothing).
    pub fn free_snapshot(&mut self, s: Snapshot) -> Result<()> {
        if s.system_id != self.id {
            return Ok(());
        }
        for st in &s.states {
            if let SavedState::Handle(h) = st {
                if let Some((c, st)) = self.handles[*h].take() {
                    self.comps[c].inst.free_fmu_state(st)?;
                }
            }
        }
        Ok(())
    }
}
