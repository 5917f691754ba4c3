//! The FMI 2.0 Co-Simulation state machine: which call is legal in which state.
//!
//! Transcribed from the FMI 2.0.4 standard, section 4.2.4 (state machine of calling sequence
//! from master to slave), the table "the allowed function calls in the respective states".

use serde::{Deserialize, Serialize};

/// States of a co-simulation slave (the "start" and "end" states have no instance).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum MachineState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

impl MachineState {
    /// One bit per state, for the table below.
    pub const fn bit(self) -> u16 {
        1 << (self as u16)
    }

    /// The standard's name of the state, for messages.
    pub fn name(self) -> &'static str {
        match self {
            MachineState::Instantiated => "instantiated",
            MachineState::InitializationMode => "initializationMode",
            MachineState::StepComplete => "stepComplete",
            MachineState::StepInProgress => "stepInProgress",
            MachineState::StepFailed => "stepFailed",
            MachineState::StepCanceled => "stepCanceled",
            MachineState::Terminated => "terminated",
            MachineState::Error => "error",
            MachineState::Fatal => "fatal",
        }
    }

    /// Every state, in declaration order.
    pub const ALL: [MachineState; 9] = [
        MachineState::Instantiated,
        MachineState::InitializationMode,
        MachineState::StepComplete,
        MachineState::StepInProgress,
        MachineState::StepFailed,
        MachineState::StepCanceled,
        MachineState::Terminated,
        MachineState::Error,
        MachineState::Fatal,
    ];
}

use MachineState as S;

const INST: u16 = S::Instantiated.bit();
const INIT: u16 = S::InitializationMode.bit();
const COMPLETE: u16 = S::StepComplete.bit();
const PROGRESS: u16 = S::StepInProgress.bit();
const FAILED: u16 = S::StepFailed.bit();
const CANCELED: u16 = S::StepCanceled.bit();
const TERMINATED: u16 = S::Terminated.bit();
const ERROR: u16 = S::Error.bit();
const FATAL: u16 = S::Fatal.bit();
const ALL_BUT_FATAL: u16 =
    INST | INIT | COMPLETE | PROGRESS | FAILED | CANCELED | TERMINATED | ERROR;
/// Reset, FreeInstance and the FMU-state functions.
const RESETTABLE: u16 = INST | INIT | COMPLETE | FAILED | CANCELED | TERMINATED | ERROR;

/// The FMI functions that take an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

impl Call {
    /// Bit set of the states in which the call is allowed (FMI 2.0.4, 4.2.4).
    /// Get* in stepFailed, stepCanceled and error are allowed "for debugging" by the standard.
    pub const fn allowed(self) -> u16 {
        match self {
            Call::SetDebugLogging => ALL_BUT_FATAL,
            Call::FreeInstance | Call::Reset => RESETTABLE,
            Call::SetupExperiment | Call::EnterInitializationMode => INST,
            Call::ExitInitializationMode => INIT,
            Call::Terminate => COMPLETE | FAILED,
            Call::GetReal | Call::GetInteger | Call::GetBoolean | Call::GetString => {
                INIT | COMPLETE | FAILED | CANCELED | TERMINATED | ERROR
            }
            Call::SetReal | Call::SetInteger | Call::SetBoolean | Call::SetString => {
                INST | INIT | COMPLETE
            }
            Call::GetFMUstate
            | Call::SetFMUstate
            | Call::FreeFMUstate
            | Call::SerializedFMUstateSize
            | Call::SerializeFMUstate
            | Call::DeSerializeFMUstate => RESETTABLE,
            Call::GetDirectionalDerivative => {
                INIT | COMPLETE | FAILED | CANCELED | TERMINATED | ERROR
            }
            Call::SetRealInputDerivatives => INST | INIT | COMPLETE,
            Call::GetRealOutputDerivatives => COMPLETE | FAILED | CANCELED | TERMINATED | ERROR,
            Call::DoStep => COMPLETE,
            Call::CancelStep => PROGRESS,
            Call::GetStatus
            | Call::GetRealStatus
            | Call::GetIntegerStatus
            | Call::GetBooleanStatus
            | Call::GetStringStatus => COMPLETE | PROGRESS | FAILED | TERMINATED,
        }
    }

    /// Whether the call is legal in `state`.
    pub fn allowed_in(self, state: MachineState) -> bool {
        self.allowed() & state.bit() != 0 && state.bit() & FATAL == 0
    }

    /// The C function name, for messages.
    pub fn name(self) -> String {
        format!("fmi2{self:?}")
    }

    /// Every call, in declaration order.
    pub const ALL: [Call; 31] = [
        Call::SetDebugLogging,
        Call::FreeInstance,
        Call::SetupExperiment,
        Call::EnterInitializationMode,
        Call::ExitInitializationMode,
        Call::Terminate,
        Call::Reset,
        Call::GetReal,
        Call::GetInteger,
        Call::GetBoolean,
        Call::GetString,
        Call::SetReal,
        Call::SetInteger,
        Call::SetBoolean,
        Call::SetString,
        Call::GetFMUstate,
        Call::SetFMUstate,
        Call::FreeFMUstate,
        Call::SerializedFMUstateSize,
        Call::SerializeFMUstate,
        Call::DeSerializeFMUstate,
        Call::GetDirectionalDerivative,
        Call::SetRealInputDerivatives,
        Call::GetRealOutputDerivatives,
        Call::DoStep,
        Call::CancelStep,
        Call::GetStatus,
        Call::GetRealStatus,
        Call::GetIntegerStatus,
        Call::GetBooleanStatus,
        Call::GetStringStatus,
    ];
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spot_checks_against_the_standard() {
        // Rows of the standard's table, checked one by one.
        assert!(Call::DoStep.allowed_in(S::StepComplete));
        assert!(!Call::DoStep.allowed_in(S::InitializationMode));
        assert!(!Call::Terminate.allowed_in(S::Error), "Terminate is not allowed after an error");
        assert!(Call::Terminate.allowed_in(S::StepFailed));
        assert!(Call::Reset.allowed_in(S::Error));
        assert!(!Call::Reset.allowed_in(S::StepInProgress));
        assert!(Call::SetupExperiment.allowed_in(S::Instantiated));
        assert!(!Call::SetupExperiment.allowed_in(S::InitializationMode));
        assert!(!Call::GetReal.allowed_in(S::Instantiated));
        assert!(Call::SetReal.allowed_in(S::StepComplete));
        assert!(!Call::SetReal.allowed_in(S::Terminated));
        assert!(Call::CancelStep.allowed_in(S::StepInProgress));
        assert!(!Call::CancelStep.allowed_in(S::StepComplete));
        assert!(Call::GetBooleanStatus.allowed_in(S::StepFailed));
        assert!(!Call::GetStatus.allowed_in(S::Instantiated));
    }

    #[test]
    fn nothing_is_allowed_in_fatal_and_everything_somewhere() {
        for c in Call::ALL {
            assert!(!c.allowed_in(S::Fatal), "{c:?}");
            assert!(S::ALL.iter().any(|s| c.allowed_in(*s)), "{c:?}");
        }
    }
}
