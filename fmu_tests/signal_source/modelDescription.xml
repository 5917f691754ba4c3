<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="SignalSource"
  guid="{5e1c7a52-3b0d-4f7e-9a61-0c2d8e4b7f13}"
  description="Piecewise-linear speed ramp and friction factor with a lubricated stretch, functions of time: the RailWear tests' coupling partner"
  generationTool="hand-written (fmu_tests/signal_source)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="SignalSource"
    canHandleVariableCommunicationStepSize="true"
    canNotUseMemoryManagementFunctions="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUstate="false"
    canSerializeFMUstate="false"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"/>
  <UnitDefinitions>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1"/>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError"/>
    <Category name="logAll"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="speed" valueReference="1" causality="output" variability="continuous"
      description="Speed: speed_start until ramp_start, linear to speed_end at ramp_end, then speed_end">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="friction" valueReference="2" causality="output" variability="continuous"
      description="Friction factor: friction_dry, except friction_lubricated from lubricated_start to lubricated_end with linear ramps of friction_ramp at both ends">
      <Real unit="1"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="speed_start" valueReference="10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" min="0" start="22.22222222222222"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="speed_end" valueReference="11" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" min="0" start="33.333333333333336"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="ramp_start" valueReference="12" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="4.5"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="ramp_end" valueReference="13" causality="parameter" variability="tunable" initial="exact"
      description="At least ramp_start (equal: a step)">
      <Real unit="s" start="6.5"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="friction_dry" valueReference="20" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0" start="1"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="friction_lubricated" valueReference="21" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0" start="0.3"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="lubricated_start" valueReference="22" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="8.005"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="lubricated_end" valueReference="23" causality="parameter" variability="tunable" initial="exact"
      description="At least lubricated_start + friction_ramp">
      <Real unit="s" start="9.005"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="friction_ramp" valueReference="24" causality="parameter" variability="tunable" initial="exact"
      description="Duration of each friction ramp (0: steps)">
      <Real unit="s" min="0" start="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="2"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
