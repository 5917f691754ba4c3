<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RailWear" guid="{794b94b3-e473-19be-a85c-1f74f7677981}" description="Coupled vehicle-track-contact-wear model of a half passenger car curving (Jin et al. 2009)" author="RailWear project" version="0.1.0" license="MIT" generationTool="railwear 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="RailWear" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="mm2" factor="1000000"/>
    </Unit>
    <Unit name="m3/m">
      <BaseUnit m="2"/>
      <DisplayUnit name="mm3/mm" factor="1000000"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="mm3" factor="1000000000"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s/m">
      <BaseUnit m="-1" s="1"/>
    </Unit>
    <Unit name="kg/J">
      <BaseUnit m="-2" s="2"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes and the calls that make them"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal, with the reason"/>
    <Category name="logAll" description="Everything, including every value set and resolved resource"/>
    <Category name="logProgress" description="Progress of doStep along the route"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="19.485" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="speed" valueReference="1" description="Vehicle speed v along the route (paper: 80, 100, 120 km/h); tunable between steps; at least 0.1 m/s (the creepages divide by it)" causality="parameter" variability="tunable">
      <Real unit="m/s" displayUnit="km/h" min="0.1" max="100" start="27.77777777777778"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="superelevation" valueReference="2" description="Super-elevation h_t of the outer (left, high) rail in the circle (paper: 100-180 mm)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0" max="0.2" start="0.1"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="rail_cant" valueReference="3" description="Rail cant (inclination) alpha_t as a number 1/N: 0.025 for 1:40 (paper: 1/20, 1/30, 1/40)" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="0.1" start="0.025"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="friction_coefficient" valueReference="4" description="Coulomb friction coefficient f = f&apos; between wheel and rail (paper: 0.3); 0.01 to 1" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="1" start="0.3"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="wear_coefficient" valueReference="5" description="Wear coefficient C_w: mass removed per frictional work, kg/J. The paper writes 1e-9 kg/(N m); its Table 1 magnitudes follow only with the work density in N/mm, i.e. 1e-6 kg/J, the default here" causality="parameter" variability="fixed">
      <Real unit="kg/J" min="0" max="0.001" start="1e-6"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="curve.radius" valueReference="10" description="Radius R_0 of the circular curve (paper: 800 m); the curve bends to the right. At least a / psi_max (104 m): below it the leading wheelset&apos;s attack angle leaves the contact table (refused at initialization)" causality="parameter" variability="fixed">
      <Real unit="m" min="50" max="100000" start="800"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="curve.circle_length" valueReference="11" description="Length l_c of the circular arc (paper: 200 m)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" max="10000" start="200"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="curve.transition_length" valueReference="12" description="Length l_ct of each clothoid transition curve (paper: 120 m)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" max="1000" start="120"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="curve.tangent_length" valueReference="13" description="Length of the tangent track before and after the curve (not in the paper)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" max="10000" start="50"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="wheel_profile" valueReference="1" description="Wheel profile: a built-in name (S1002, LMA, or LM: the paper&apos;s wheel, APPROXIMATE, built from a digitised copy) or a profile file (resource name or path)" causality="parameter" variability="fixed">
      <String start="S1002"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="rail_profile" valueReference="2" description="Rail profile: a built-in name (60E1 or UIC60, or CHN60: the paper&apos;s rail) or a profile file (resource name or path)" causality="parameter" variability="fixed">
      <String start="60E1"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="wear.scale" valueReference="20" description="Real vehicle passes each simulated pass stands for (acceleration of the wear prediction); the step guard lowers it when a pass would wear more than 10 um" causality="parameter" variability="fixed">
      <Real unit="1" min="1e-6" max="1000000000" start="1"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="wear.window" valueReference="24" description="Length of the route interval around the analysis section (middle of the circle) the wear loop covers (contact samples, wear map); a pass ends when the trailing wheelset leaves it; 0: the whole route" causality="parameter" variability="fixed">
      <Real unit="m" min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="contact.element_size" valueReference="21" description="Element size of the rolling-contact grid in both directions (paper: 0.8 mm)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="1e-5" max="0.005" start="0.0008"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="contact.sample_spacing" valueReference="22" description="Spacing of the rolling-contact samples along the route outside the analysis section (default 0.1 m; at most the 0.5 m wear-map section)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0001" max="0.5" start="0.1"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="contact.analysis_sample_spacing" valueReference="23" description="Spacing of the rolling-contact samples inside the 0.5 m analysis section at the middle of the circle (default one element, 0.8 mm)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.0001" max="0.5" start="0.0008"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="contact.normal_damping" valueReference="25" description="Hunt and Crossley&apos;s damping alpha of the wheel-rail normal contact: load C_H delta^1.5 (1 + 3/2 alpha d(delta)/dt), an impact at normal speed v rebounding with e ~ 1 - alpha v (default 1 s/m: 0.9 at 0.1 m/s; not in the paper). 0: the paper&apos;s elastic eq. (1), whose loads in hard two-point flange contact of sharp curves can swing until the wheelset loses contact; the paper&apos;s case is unchanged to 4 digits" causality="parameter" variability="fixed">
      <Real unit="s/m" min="0" max="10" start="1"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="track.gauge" valueReference="26" description="Track gauge between the gauge points of the two rails (default 1435 mm)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="1" max="1.7" start="1.435"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="track.gauge_depth" valueReference="27" description="Depth of the gauge point below the rail top; 0 (default): the rail profile&apos;s practice, 16 mm for CHN60 (Chinese), 14 mm for any other rail (EN 13848-1)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0" max="0.05" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="wheelset.back_to_back" valueReference="28" description="Back-to-back distance of the wheels&apos; inner faces; 0 (default): the wheel profile&apos;s practice, 1353 mm for LM and LMA (Chinese), 1360 mm for any other wheel (EN 13260). The tread datums sit 70 mm outside the inner faces" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0" max="1.6" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="wear.passes" valueReference="1" description="Simulated vehicle passes of one simulation: the route is run again on the worn rails" causality="parameter" variability="fixed">
      <Integer min="1" max="1000000" start="1"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="track.modes" valueReference="2" description="Modes of each rail beam (vertical, lateral, torsion) of the flexible track (paper: 120)" causality="parameter" variability="fixed">
      <Integer min="1" max="2000" start="120"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="contact.nx" valueReference="3" description="Elements of the rolling-contact grid in the rolling direction (paper: 21)" causality="parameter" variability="fixed">
      <Integer min="5" max="200" start="21"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="contact.ny" valueReference="4" description="Elements of the rolling-contact grid across the rail (paper: 21)" causality="parameter" variability="fixed">
      <Integer min="5" max="200" start="21"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="fields_wheel" valueReference="5" description="Wheel 1..4 whose pressure, traction and stick/slip fields at the analysis section go to fields_file" causality="parameter" variability="fixed">
      <Integer min="1" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="contact.table_points" valueReference="6" description="Lateral wheelset positions of the contact-geometry table over -12..12 mm (default 241, 0.1 mm apart); fewer build the table faster at ExitInitializationMode but locate the contact jumps less well: on a rigid track 61 ran 500 m of the default route, 21 lost contact after 65 m" causality="parameter" variability="fixed">
      <Integer min="5" max="100001" start="241"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="track.flexible" valueReference="1" description="true: the flexible track of the paper (rail beams, sleepers, ballast); false: a rigid track" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="contact.transient_at_analysis" valueReference="2" description="true: transient rolling from rest in steps of one element (the paper&apos;s Fig. 13) at the analysis section; false: steady rolling" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="contact.worker_thread" valueReference="3" description="true: the contact samples are solved on two worker threads (one per wheelset) beside the dynamics (same results, about 1.4 times as fast on two free cores); false: all on the calling thread" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="speed_from_input" valueReference="4" description="true: the vehicle runs at the input speed_input, which may change at every step (route positions, contact samples and the wear per metre follow the actual speed); false: at the tunable parameter speed" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="fields_file" valueReference="3" description="File the chosen wheel&apos;s pressure, traction and stick/slip fields at the analysis section are written to (CSV, or JSON by the .json extension); empty: none" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="position" valueReference="100" description="Position of the bogie centre along the route (m from the route start; restarts with each pass)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="speed_input" valueReference="200" description="Vehicle speed v along the route when speed_from_input is true (the vehicle follows it from the step after it is set; held over each step); ignored otherwise" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" min="0.1" max="100" start="27.77777777777778"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="carbody.external_force_lateral" valueReference="201" description="External lateral force on the half carbody at its centre of gravity (+right, towards the low rail; track frame), e.g. from a wind or full-vehicle model" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="-500000" max="500000" start="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="carbody.external_force_vertical" valueReference="202" description="External vertical force on the half carbody at its centre of gravity (+down; track frame)" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="-500000" max="500000" start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="carbody.external_roll_moment" valueReference="203" description="External roll moment on the half carbody about its centre of gravity (right-handed about +X, forward: positive lowers the right, low side)" causality="input" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m" min="-500000" max="500000" start="0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="wheelset[1].brake_torque" valueReference="2021" description="Brake torque on wheelset 1 about its axle (positive braking, against the rolling; negative drives), carried by the longitudinal creep forces: -T / r0 in total in steady state" causality="input" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="wheelset[1].irregularity.lateral" valueReference="2022" description="Track alignment irregularity under wheelset 1: lateral offset of both rails (+right, towards the low rail)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-0.02" max="0.02" start="0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="wheelset[1].irregularity.vertical" valueReference="2023" description="Track vertical level irregularity under wheelset 1: mean vertical offset of both rails (+down)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-0.02" max="0.02" start="0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="wheelset[1].irregularity.cross_level" valueReference="2024" description="Track cross-level irregularity under wheelset 1: height of rail 1 (left, high) above rail 2 (right, low), m; positive adds to the super-elevation (rail 1 up by half, rail 2 down by half)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-0.02" max="0.02" start="0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="wheelset[2].brake_torque" valueReference="2121" description="Brake torque on wheelset 2 about its axle (positive braking, against the rolling; negative drives), carried by the longitudinal creep forces: -T / r0 in total in steady state" causality="input" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="wheelset[2].irregularity.lateral" valueReference="2122" description="Track alignment irregularity under wheelset 2: lateral offset of both rails (+right, towards the low rail)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-0.02" max="0.02" start="0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="wheelset[2].irregularity.vertical" valueReference="2123" description="Track vertical level irregularity under wheelset 2: mean vertical offset of both rails (+down)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-0.02" max="0.02" start="0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="wheelset[2].irregularity.cross_level" valueReference="2124" description="Track cross-level irregularity under wheelset 2: height of rail 1 (left, high) above rail 2 (right, low), m; positive adds to the super-elevation (rail 1 up by half, rail 2 down by half)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-0.02" max="0.02" start="0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="rail[1].friction_factor" valueReference="3010" description="Factor on friction_coefficient on rail 1 (left, high): the dynamics&apos; creep forces, the rolling-contact solve and so the wear see factor x f (at most 1, checked at the step); e.g. 0.5 for a wet or lubricated rail" causality="input" variability="continuous">
      <Real unit="1" min="0.05" max="3" start="1"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="rail[2].friction_factor" valueReference="4010" description="Factor on friction_coefficient on rail 2 (right, low): the dynamics&apos; creep forces, the rolling-contact solve and so the wear see factor x f (at most 1, checked at the step); e.g. 0.5 for a wet or lubricated rail" causality="input" variability="continuous">
      <Real unit="1" min="0.05" max="3" start="1"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="carbody.lateral" valueReference="101" description="Half carbody lateral displacement (+right), track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="carbody.vertical" valueReference="102" description="Half carbody vertical displacement (+down), track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="carbody.roll" valueReference="103" description="Half carbody roll angle, track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="bogie.lateral" valueReference="104" description="Bogie frame lateral displacement (+right), track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="bogie.vertical" valueReference="105" description="Bogie frame vertical displacement (+down), track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="bogie.roll" valueReference="106" description="Bogie frame roll angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="bogie.pitch" valueReference="107" description="Bogie frame pitch angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="bogie.yaw" valueReference="108" description="Bogie frame yaw angle relative to the local tangent" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="wear.pass_count" valueReference="110" description="Simulated passes completed" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="wear.real_passes" valueReference="111" description="Real passes the completed simulated passes stand for (sum of the committed scales)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="wheel[1].normal_load" valueReference="1001" description="Normal load P_wrn of eq. (1) on the wheel&apos;s contacts, now (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="wheel[2].normal_load" valueReference="1101" description="Normal load P_wrn of eq. (1) on the wheel&apos;s contacts, now (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="wheel[3].normal_load" valueReference="1201" description="Normal load P_wrn of eq. (1) on the wheel&apos;s contacts, now (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="wheel[4].normal_load" valueReference="1301" description="Normal load P_wrn of eq. (1) on the wheel&apos;s contacts, now (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="wheel[1].lateral_creep_force" valueReference="1002" description="Lateral (contact-plane) creep force on the wheel, Shen-Hedrick-Elkins, now (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="wheel[2].lateral_creep_force" valueReference="1102" description="Lateral (contact-plane) creep force on the wheel, Shen-Hedrick-Elkins, now (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="wheel[3].lateral_creep_force" valueReference="1202" description="Lateral (contact-plane) creep force on the wheel, Shen-Hedrick-Elkins, now (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="wheel[4].lateral_creep_force" valueReference="1302" description="Lateral (contact-plane) creep force on the wheel, Shen-Hedrick-Elkins, now (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="wheel[1].longitudinal_creep_force" valueReference="1003" description="Longitudinal creep force on the wheel, Shen-Hedrick-Elkins, now (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="wheel[2].longitudinal_creep_force" valueReference="1103" description="Longitudinal creep force on the wheel, Shen-Hedrick-Elkins, now (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="wheel[3].longitudinal_creep_force" valueReference="1203" description="Longitudinal creep force on the wheel, Shen-Hedrick-Elkins, now (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="wheel[4].longitudinal_creep_force" valueReference="1303" description="Longitudinal creep force on the wheel, Shen-Hedrick-Elkins, now (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="wheel[1].max_pressure" valueReference="1004" description="Largest normal pressure of the latest rolling-contact sample (Kalker, eq. 4-8) (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="wheel[2].max_pressure" valueReference="1104" description="Largest normal pressure of the latest rolling-contact sample (Kalker, eq. 4-8) (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="wheel[3].max_pressure" valueReference="1204" description="Largest normal pressure of the latest rolling-contact sample (Kalker, eq. 4-8) (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="wheel[4].max_pressure" valueReference="1304" description="Largest normal pressure of the latest rolling-contact sample (Kalker, eq. 4-8) (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="wheel[1].max_lateral_traction" valueReference="1005" description="Largest |lateral traction| of the latest rolling-contact sample (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="wheel[2].max_lateral_traction" valueReference="1105" description="Largest |lateral traction| of the latest rolling-contact sample (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="wheel[3].max_lateral_traction" valueReference="1205" description="Largest |lateral traction| of the latest rolling-contact sample (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="wheel[4].max_lateral_traction" valueReference="1305" description="Largest |lateral traction| of the latest rolling-contact sample (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="wheel[1].max_longitudinal_traction" valueReference="1006" description="Largest |longitudinal traction| of the latest rolling-contact sample (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="wheel[2].max_longitudinal_traction" valueReference="1106" description="Largest |longitudinal traction| of the latest rolling-contact sample (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="wheel[3].max_longitudinal_traction" valueReference="1206" description="Largest |longitudinal traction| of the latest rolling-contact sample (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="wheel[4].max_longitudinal_traction" valueReference="1306" description="Largest |longitudinal traction| of the latest rolling-contact sample (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="wheel[1].wear_volume" valueReference="1007" description="Rail wear volume per metre of rail this pass at the analysis section by this wheel (eqs. 9-12), from the samples in that section (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/m" displayUnit="mm3/mm"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="wheel[2].wear_volume" valueReference="1107" description="Rail wear volume per metre of rail this pass at the analysis section by this wheel (eqs. 9-12), from the samples in that section (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/m" displayUnit="mm3/mm"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="wheel[3].wear_volume" valueReference="1207" description="Rail wear volume per metre of rail this pass at the analysis section by this wheel (eqs. 9-12), from the samples in that section (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/m" displayUnit="mm3/mm"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="wheel[4].wear_volume" valueReference="1307" description="Rail wear volume per metre of rail this pass at the analysis section by this wheel (eqs. 9-12), from the samples in that section (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/m" displayUnit="mm3/mm"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="wheel[1].contact_area" valueReference="1008" description="Contact area of the latest rolling-contact sample (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="wheel[2].contact_area" valueReference="1108" description="Contact area of the latest rolling-contact sample (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="wheel[3].contact_area" valueReference="1208" description="Contact area of the latest rolling-contact sample (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="wheel[4].contact_area" valueReference="1308" description="Contact area of the latest rolling-contact sample (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="wheel[1].stick_area" valueReference="1009" description="Stick area of the latest rolling-contact sample (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="wheel[2].stick_area" valueReference="1109" description="Stick area of the latest rolling-contact sample (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="wheel[3].stick_area" valueReference="1209" description="Stick area of the latest rolling-contact sample (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="wheel[4].stick_area" valueReference="1309" description="Stick area of the latest rolling-contact sample (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="wheel[1].slip_area" valueReference="1010" description="Slip area of the latest rolling-contact sample (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="wheel[2].slip_area" valueReference="1110" description="Slip area of the latest rolling-contact sample (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="wheel[3].slip_area" valueReference="1210" description="Slip area of the latest rolling-contact sample (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="wheel[4].slip_area" valueReference="1310" description="Slip area of the latest rolling-contact sample (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="wheel[1].creepage_longitudinal" valueReference="1011" description="Longitudinal creepage of the primary contact, now (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="wheel[2].creepage_longitudinal" valueReference="1111" description="Longitudinal creepage of the primary contact, now (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="wheel[3].creepage_longitudinal" valueReference="1211" description="Longitudinal creepage of the primary contact, now (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="wheel[4].creepage_longitudinal" valueReference="1311" description="Longitudinal creepage of the primary contact, now (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="wheel[1].creepage_lateral" valueReference="1012" description="Lateral creepage of the primary contact, now (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="wheel[2].creepage_lateral" valueReference="1112" description="Lateral creepage of the primary contact, now (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="wheel[3].creepage_lateral" valueReference="1212" description="Lateral creepage of the primary contact, now (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="wheel[4].creepage_lateral" valueReference="1312" description="Lateral creepage of the primary contact, now (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="wheel[1].creepage_spin" valueReference="1013" description="Spin creepage of the primary contact, now (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="wheel[2].creepage_spin" valueReference="1113" description="Spin creepage of the primary contact, now (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="wheel[3].creepage_spin" valueReference="1213" description="Spin creepage of the primary contact, now (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="wheel[4].creepage_spin" valueReference="1313" description="Spin creepage of the primary contact, now (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="wheel[1].contact_angle" valueReference="1014" description="Contact angle delta_k of the primary contact, now (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="wheel[2].contact_angle" valueReference="1114" description="Contact angle delta_k of the primary contact, now (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="wheel[3].contact_angle" valueReference="1214" description="Contact angle delta_k of the primary contact, now (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="wheel[4].contact_angle" valueReference="1314" description="Contact angle delta_k of the primary contact, now (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="wheel[1].vertical_load" valueReference="1015" description="Vertical load P_wrz of eq. (2) on the rail, now (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="wheel[2].vertical_load" valueReference="1115" description="Vertical load P_wrz of eq. (2) on the rail, now (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="wheel[3].vertical_load" valueReference="1215" description="Vertical load P_wrz of eq. (2) on the rail, now (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="wheel[4].vertical_load" valueReference="1315" description="Vertical load P_wrz of eq. (2) on the rail, now (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="wheel[1].derailment_quotient" valueReference="1016" description="Derailment quotient Y/Q: lateral force pushing the rail outwards over the vertical load, now (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="wheel[2].derailment_quotient" valueReference="1116" description="Derailment quotient Y/Q: lateral force pushing the rail outwards over the vertical load, now (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="wheel[3].derailment_quotient" valueReference="1216" description="Derailment quotient Y/Q: lateral force pushing the rail outwards over the vertical load, now (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="wheel[4].derailment_quotient" valueReference="1316" description="Derailment quotient Y/Q: lateral force pushing the rail outwards over the vertical load, now (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="wheel[1].unloading_ratio" valueReference="1017" description="Wheel unloading ratio (Q_static - Q) / Q_static, now (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="wheel[2].unloading_ratio" valueReference="1117" description="Wheel unloading ratio (Q_static - Q) / Q_static, now (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="wheel[3].unloading_ratio" valueReference="1217" description="Wheel unloading ratio (Q_static - Q) / Q_static, now (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="wheel[4].unloading_ratio" valueReference="1317" description="Wheel unloading ratio (Q_static - Q) / Q_static, now (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="wheel[1].rail_contact_y" valueReference="1018" description="Lateral position of the primary contact on the rail profile (the geometry&apos;s rail frame), now (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="wheel[2].rail_contact_y" valueReference="1118" description="Lateral position of the primary contact on the rail profile (the geometry&apos;s rail frame), now (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="wheel[3].rail_contact_y" valueReference="1218" description="Lateral position of the primary contact on the rail profile (the geometry&apos;s rail frame), now (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="wheel[4].rail_contact_y" valueReference="1318" description="Lateral position of the primary contact on the rail profile (the geometry&apos;s rail frame), now (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="wheel[1].wheel_contact_y" valueReference="1019" description="Lateral position of the primary contact on the wheel profile (the geometry&apos;s wheel frame), now (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="wheel[2].wheel_contact_y" valueReference="1119" description="Lateral position of the primary contact on the wheel profile (the geometry&apos;s wheel frame), now (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="wheel[3].wheel_contact_y" valueReference="1219" description="Lateral position of the primary contact on the wheel profile (the geometry&apos;s wheel frame), now (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="wheel[4].wheel_contact_y" valueReference="1319" description="Lateral position of the primary contact on the wheel profile (the geometry&apos;s wheel frame), now (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="wheel[1].rail_vertical_deflection" valueReference="1020" description="Vertical rail displacement under the wheel (+down), now (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="wheel[2].rail_vertical_deflection" valueReference="1120" description="Vertical rail displacement under the wheel (+down), now (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="wheel[3].rail_vertical_deflection" valueReference="1220" description="Vertical rail displacement under the wheel (+down), now (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="wheel[4].rail_vertical_deflection" valueReference="1320" description="Vertical rail displacement under the wheel (+down), now (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="wheel[1].rail_lateral_deflection" valueReference="1021" description="Lateral rail displacement under the wheel (+right), now (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="wheel[2].rail_lateral_deflection" valueReference="1121" description="Lateral rail displacement under the wheel (+right), now (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="wheel[3].rail_lateral_deflection" valueReference="1221" description="Lateral rail displacement under the wheel (+right), now (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="wheel[4].rail_lateral_deflection" valueReference="1321" description="Lateral rail displacement under the wheel (+right), now (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="wheel[1].analysis.normal_load" valueReference="1031" description="Normal load of the rolling-contact sample nearest the analysis section, held (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="wheel[2].analysis.normal_load" valueReference="1131" description="Normal load of the rolling-contact sample nearest the analysis section, held (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="wheel[3].analysis.normal_load" valueReference="1231" description="Normal load of the rolling-contact sample nearest the analysis section, held (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="wheel[4].analysis.normal_load" valueReference="1331" description="Normal load of the rolling-contact sample nearest the analysis section, held (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="wheel[1].analysis.lateral_creep_force" valueReference="1032" description="Lateral creep force (Kalker) of the sample nearest the analysis section, held (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="wheel[2].analysis.lateral_creep_force" valueReference="1132" description="Lateral creep force (Kalker) of the sample nearest the analysis section, held (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="wheel[3].analysis.lateral_creep_force" valueReference="1232" description="Lateral creep force (Kalker) of the sample nearest the analysis section, held (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="wheel[4].analysis.lateral_creep_force" valueReference="1332" description="Lateral creep force (Kalker) of the sample nearest the analysis section, held (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="wheel[1].analysis.longitudinal_creep_force" valueReference="1033" description="Longitudinal creep force (Kalker) of the sample nearest the analysis section, held (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="wheel[2].analysis.longitudinal_creep_force" valueReference="1133" description="Longitudinal creep force (Kalker) of the sample nearest the analysis section, held (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="wheel[3].analysis.longitudinal_creep_force" valueReference="1233" description="Longitudinal creep force (Kalker) of the sample nearest the analysis section, held (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="wheel[4].analysis.longitudinal_creep_force" valueReference="1333" description="Longitudinal creep force (Kalker) of the sample nearest the analysis section, held (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="wheel[1].analysis.max_pressure" valueReference="1034" description="Largest normal pressure at the analysis section, held (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="wheel[2].analysis.max_pressure" valueReference="1134" description="Largest normal pressure at the analysis section, held (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="wheel[3].analysis.max_pressure" valueReference="1234" description="Largest normal pressure at the analysis section, held (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="wheel[4].analysis.max_pressure" valueReference="1334" description="Largest normal pressure at the analysis section, held (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="wheel[1].analysis.max_lateral_traction" valueReference="1035" description="Largest |lateral traction| at the analysis section, held (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="wheel[2].analysis.max_lateral_traction" valueReference="1135" description="Largest |lateral traction| at the analysis section, held (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="wheel[3].analysis.max_lateral_traction" valueReference="1235" description="Largest |lateral traction| at the analysis section, held (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="wheel[4].analysis.max_lateral_traction" valueReference="1335" description="Largest |lateral traction| at the analysis section, held (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="wheel[1].analysis.max_longitudinal_traction" valueReference="1036" description="Largest |longitudinal traction| at the analysis section, held (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="wheel[2].analysis.max_longitudinal_traction" valueReference="1136" description="Largest |longitudinal traction| at the analysis section, held (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="wheel[3].analysis.max_longitudinal_traction" valueReference="1236" description="Largest |longitudinal traction| at the analysis section, held (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="wheel[4].analysis.max_longitudinal_traction" valueReference="1336" description="Largest |longitudinal traction| at the analysis section, held (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="wheel[1].analysis.wear_volume" valueReference="1037" description="Wear volume per metre of rail of one passage of this wheel at the sample nearest the analysis section (eqs. 9-12) (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/m" displayUnit="mm3/mm"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="wheel[2].analysis.wear_volume" valueReference="1137" description="Wear volume per metre of rail of one passage of this wheel at the sample nearest the analysis section (eqs. 9-12) (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/m" displayUnit="mm3/mm"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="wheel[3].analysis.wear_volume" valueReference="1237" description="Wear volume per metre of rail of one passage of this wheel at the sample nearest the analysis section (eqs. 9-12) (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/m" displayUnit="mm3/mm"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="wheel[4].analysis.wear_volume" valueReference="1337" description="Wear volume per metre of rail of one passage of this wheel at the sample nearest the analysis section (eqs. 9-12) (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/m" displayUnit="mm3/mm"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="wheel[1].analysis.contact_area" valueReference="1038" description="Contact area at the analysis section, held (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="wheel[2].analysis.contact_area" valueReference="1138" description="Contact area at the analysis section, held (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="wheel[3].analysis.contact_area" valueReference="1238" description="Contact area at the analysis section, held (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="wheel[4].analysis.contact_area" valueReference="1338" description="Contact area at the analysis section, held (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="wheel[1].analysis.stick_area" valueReference="1039" description="Stick area at the analysis section, held (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="wheel[2].analysis.stick_area" valueReference="1139" description="Stick area at the analysis section, held (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="wheel[3].analysis.stick_area" valueReference="1239" description="Stick area at the analysis section, held (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="wheel[4].analysis.stick_area" valueReference="1339" description="Stick area at the analysis section, held (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="wheel[1].analysis.slip_area" valueReference="1040" description="Slip area at the analysis section, held (wheel 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="wheel[2].analysis.slip_area" valueReference="1140" description="Slip area at the analysis section, held (wheel 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="wheel[3].analysis.slip_area" valueReference="1240" description="Slip area at the analysis section, held (wheel 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="wheel[4].analysis.slip_area" valueReference="1340" description="Slip area at the analysis section, held (wheel 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="wheelset[1].lateral_displacement" valueReference="2001" description="Lateral displacement Y_wi from the track centre line (+right, towards the low rail), now (wheelset 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="wheelset[2].lateral_displacement" valueReference="2101" description="Lateral displacement Y_wi from the track centre line (+right, towards the low rail), now (wheelset 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="wheelset[1].attack_angle" valueReference="2002" description="Attack angle: yaw relative to the local tangent, positive with the front towards the high (outer) rail as in the paper&apos;s Table 1, now (wheelset 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="wheelset[2].attack_angle" valueReference="2102" description="Attack angle: yaw relative to the local tangent, positive with the front towards the high (outer) rail as in the paper&apos;s Table 1, now (wheelset 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="wheelset[1].track_lateral_force" valueReference="2003" description="Track lateral force: sum of the two wheels&apos; lateral forces on the rails (+right), now (wheelset 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="wheelset[2].track_lateral_force" valueReference="2103" description="Track lateral force: sum of the two wheels&apos; lateral forces on the rails (+right), now (wheelset 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="wheelset[1].position" valueReference="2004" description="Route position of the wheelset (m from the route start, restarting with each pass): the bogie centre&apos;s plus (wheelset 1) or minus (wheelset 2) the half wheelbase (wheelset 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="wheelset[2].position" valueReference="2104" description="Route position of the wheelset (m from the route start, restarting with each pass): the bogie centre&apos;s plus (wheelset 1) or minus (wheelset 2) the half wheelbase (wheelset 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="wheelset[1].longitudinal_force" valueReference="2005" description="Total longitudinal creep force on the wheelset: the two wheels&apos; longitudinal creep forces summed (+forward; a brake torque T gives -T / r0 in steady state), now (wheelset 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="wheelset[2].longitudinal_force" valueReference="2105" description="Total longitudinal creep force on the wheelset: the two wheels&apos; longitudinal creep forces summed (+forward; a brake torque T gives -T / r0 in steady state), now (wheelset 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="wheelset[1].analysis.lateral_displacement" valueReference="2011" description="Lateral displacement at the analysis section, held (wheelset 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="wheelset[2].analysis.lateral_displacement" valueReference="2111" description="Lateral displacement at the analysis section, held (wheelset 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="wheelset[1].analysis.attack_angle" valueReference="2012" description="Attack angle at the analysis section, held (wheelset 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="wheelset[2].analysis.attack_angle" valueReference="2112" description="Attack angle at the analysis section, held (wheelset 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="rail[1].worn_area" valueReference="3001" description="Worn area of the rail head at the analysis section (m3 per m of rail), cumulative over the passes with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="rail[1].cumulative_wear_volume" valueReference="3002" description="Wear volume of the whole mapped rail, cumulative over the passes with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="mm3"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="rail[1].max_wear_depth" valueReference="3003" description="Largest wear depth across the head at the analysis section, with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="rail[1].wear_y[1]" valueReference="3101" description="Lateral position y_1 across the rail head (rail profile frame) of wear_depth[1] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.04"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="rail[1].wear_depth[1]" valueReference="3401" description="Wear depth at y_1 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="rail[1].wear_y[2]" valueReference="3102" description="Lateral position y_2 across the rail head (rail profile frame) of wear_depth[2] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0395"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="rail[1].wear_depth[2]" valueReference="3402" description="Wear depth at y_2 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="rail[1].wear_y[3]" valueReference="3103" description="Lateral position y_3 across the rail head (rail profile frame) of wear_depth[3] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.039"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="rail[1].wear_depth[3]" valueReference="3403" description="Wear depth at y_3 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="rail[1].wear_y[4]" valueReference="3104" description="Lateral position y_4 across the rail head (rail profile frame) of wear_depth[4] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0385"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="rail[1].wear_depth[4]" valueReference="3404" description="Wear depth at y_4 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="rail[1].wear_y[5]" valueReference="3105" description="Lateral position y_5 across the rail head (rail profile frame) of wear_depth[5] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.038"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="rail[1].wear_depth[5]" valueReference="3405" description="Wear depth at y_5 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="rail[1].wear_y[6]" valueReference="3106" description="Lateral position y_6 across the rail head (rail profile frame) of wear_depth[6] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0375"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="rail[1].wear_depth[6]" valueReference="3406" description="Wear depth at y_6 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="rail[1].wear_y[7]" valueReference="3107" description="Lateral position y_7 across the rail head (rail profile frame) of wear_depth[7] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.037"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="rail[1].wear_depth[7]" valueReference="3407" description="Wear depth at y_7 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="rail[1].wear_y[8]" valueReference="3108" description="Lateral position y_8 across the rail head (rail profile frame) of wear_depth[8] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0365"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="rail[1].wear_depth[8]" valueReference="3408" description="Wear depth at y_8 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="rail[1].wear_y[9]" valueReference="3109" description="Lateral position y_9 across the rail head (rail profile frame) of wear_depth[9] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.036000000000000004"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="rail[1].wear_depth[9]" valueReference="3409" description="Wear depth at y_9 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="rail[1].wear_y[10]" valueReference="3110" description="Lateral position y_10 across the rail head (rail profile frame) of wear_depth[10] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.035500000000000004"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="rail[1].wear_depth[10]" valueReference="3410" description="Wear depth at y_10 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="rail[1].wear_y[11]" valueReference="3111" description="Lateral position y_11 across the rail head (rail profile frame) of wear_depth[11] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.035"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="rail[1].wear_depth[11]" valueReference="3411" description="Wear depth at y_11 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="rail[1].wear_y[12]" valueReference="3112" description="Lateral position y_12 across the rail head (rail profile frame) of wear_depth[12] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0345"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="rail[1].wear_depth[12]" valueReference="3412" description="Wear depth at y_12 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="rail[1].wear_y[13]" valueReference="3113" description="Lateral position y_13 across the rail head (rail profile frame) of wear_depth[13] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.034"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="rail[1].wear_depth[13]" valueReference="3413" description="Wear depth at y_13 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="rail[1].wear_y[14]" valueReference="3114" description="Lateral position y_14 across the rail head (rail profile frame) of wear_depth[14] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0335"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="rail[1].wear_depth[14]" valueReference="3414" description="Wear depth at y_14 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="rail[1].wear_y[15]" valueReference="3115" description="Lateral position y_15 across the rail head (rail profile frame) of wear_depth[15] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.033"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="rail[1].wear_depth[15]" valueReference="3415" description="Wear depth at y_15 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="rail[1].wear_y[16]" valueReference="3116" description="Lateral position y_16 across the rail head (rail profile frame) of wear_depth[16] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0325"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="rail[1].wear_depth[16]" valueReference="3416" description="Wear depth at y_16 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="rail[1].wear_y[17]" valueReference="3117" description="Lateral position y_17 across the rail head (rail profile frame) of wear_depth[17] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.032"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="rail[1].wear_depth[17]" valueReference="3417" description="Wear depth at y_17 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="rail[1].wear_y[18]" valueReference="3118" description="Lateral position y_18 across the rail head (rail profile frame) of wear_depth[18] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0315"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="rail[1].wear_depth[18]" valueReference="3418" description="Wear depth at y_18 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="rail[1].wear_y[19]" valueReference="3119" description="Lateral position y_19 across the rail head (rail profile frame) of wear_depth[19] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.031"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="rail[1].wear_depth[19]" valueReference="3419" description="Wear depth at y_19 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="rail[1].wear_y[20]" valueReference="3120" description="Lateral position y_20 across the rail head (rail profile frame) of wear_depth[20] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0305"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="rail[1].wear_depth[20]" valueReference="3420" description="Wear depth at y_20 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="rail[1].wear_y[21]" valueReference="3121" description="Lateral position y_21 across the rail head (rail profile frame) of wear_depth[21] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.03"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="rail[1].wear_depth[21]" valueReference="3421" description="Wear depth at y_21 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="rail[1].wear_y[22]" valueReference="3122" description="Lateral position y_22 across the rail head (rail profile frame) of wear_depth[22] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0295"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="rail[1].wear_depth[22]" valueReference="3422" description="Wear depth at y_22 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="rail[1].wear_y[23]" valueReference="3123" description="Lateral position y_23 across the rail head (rail profile frame) of wear_depth[23] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.029"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="rail[1].wear_depth[23]" valueReference="3423" description="Wear depth at y_23 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="rail[1].wear_y[24]" valueReference="3124" description="Lateral position y_24 across the rail head (rail profile frame) of wear_depth[24] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0285"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="rail[1].wear_depth[24]" valueReference="3424" description="Wear depth at y_24 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="rail[1].wear_y[25]" valueReference="3125" description="Lateral position y_25 across the rail head (rail profile frame) of wear_depth[25] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.028"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="rail[1].wear_depth[25]" valueReference="3425" description="Wear depth at y_25 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="rail[1].wear_y[26]" valueReference="3126" description="Lateral position y_26 across the rail head (rail profile frame) of wear_depth[26] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0275"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="rail[1].wear_depth[26]" valueReference="3426" description="Wear depth at y_26 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="rail[1].wear_y[27]" valueReference="3127" description="Lateral position y_27 across the rail head (rail profile frame) of wear_depth[27] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.027"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="rail[1].wear_depth[27]" valueReference="3427" description="Wear depth at y_27 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="rail[1].wear_y[28]" valueReference="3128" description="Lateral position y_28 across the rail head (rail profile frame) of wear_depth[28] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.026500000000000003"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="rail[1].wear_depth[28]" valueReference="3428" description="Wear depth at y_28 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="rail[1].wear_y[29]" valueReference="3129" description="Lateral position y_29 across the rail head (rail profile frame) of wear_depth[29] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.026000000000000002"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="rail[1].wear_depth[29]" valueReference="3429" description="Wear depth at y_29 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="rail[1].wear_y[30]" valueReference="3130" description="Lateral position y_30 across the rail head (rail profile frame) of wear_depth[30] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.025500000000000002"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="rail[1].wear_depth[30]" valueReference="3430" description="Wear depth at y_30 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="rail[1].wear_y[31]" valueReference="3131" description="Lateral position y_31 across the rail head (rail profile frame) of wear_depth[31] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.025"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="rail[1].wear_depth[31]" valueReference="3431" description="Wear depth at y_31 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="rail[1].wear_y[32]" valueReference="3132" description="Lateral position y_32 across the rail head (rail profile frame) of wear_depth[32] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0245"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="rail[1].wear_depth[32]" valueReference="3432" description="Wear depth at y_32 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="rail[1].wear_y[33]" valueReference="3133" description="Lateral position y_33 across the rail head (rail profile frame) of wear_depth[33] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.024"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="rail[1].wear_depth[33]" valueReference="3433" description="Wear depth at y_33 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="rail[1].wear_y[34]" valueReference="3134" description="Lateral position y_34 across the rail head (rail profile frame) of wear_depth[34] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0235"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="rail[1].wear_depth[34]" valueReference="3434" description="Wear depth at y_34 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="rail[1].wear_y[35]" valueReference="3135" description="Lateral position y_35 across the rail head (rail profile frame) of wear_depth[35] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.023"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="rail[1].wear_depth[35]" valueReference="3435" description="Wear depth at y_35 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="rail[1].wear_y[36]" valueReference="3136" description="Lateral position y_36 across the rail head (rail profile frame) of wear_depth[36] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0225"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="rail[1].wear_depth[36]" valueReference="3436" description="Wear depth at y_36 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="rail[1].wear_y[37]" valueReference="3137" description="Lateral position y_37 across the rail head (rail profile frame) of wear_depth[37] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.022"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="rail[1].wear_depth[37]" valueReference="3437" description="Wear depth at y_37 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="rail[1].wear_y[38]" valueReference="3138" description="Lateral position y_38 across the rail head (rail profile frame) of wear_depth[38] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.021500000000000002"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="rail[1].wear_depth[38]" valueReference="3438" description="Wear depth at y_38 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="rail[1].wear_y[39]" valueReference="3139" description="Lateral position y_39 across the rail head (rail profile frame) of wear_depth[39] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.021"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="rail[1].wear_depth[39]" valueReference="3439" description="Wear depth at y_39 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="rail[1].wear_y[40]" valueReference="3140" description="Lateral position y_40 across the rail head (rail profile frame) of wear_depth[40] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0205"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="rail[1].wear_depth[40]" valueReference="3440" description="Wear depth at y_40 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="rail[1].wear_y[41]" valueReference="3141" description="Lateral position y_41 across the rail head (rail profile frame) of wear_depth[41] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.02"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="rail[1].wear_depth[41]" valueReference="3441" description="Wear depth at y_41 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="rail[1].wear_y[42]" valueReference="3142" description="Lateral position y_42 across the rail head (rail profile frame) of wear_depth[42] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0195"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="rail[1].wear_depth[42]" valueReference="3442" description="Wear depth at y_42 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="rail[1].wear_y[43]" valueReference="3143" description="Lateral position y_43 across the rail head (rail profile frame) of wear_depth[43] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.019"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="rail[1].wear_depth[43]" valueReference="3443" description="Wear depth at y_43 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="rail[1].wear_y[44]" valueReference="3144" description="Lateral position y_44 across the rail head (rail profile frame) of wear_depth[44] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0185"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="rail[1].wear_depth[44]" valueReference="3444" description="Wear depth at y_44 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="rail[1].wear_y[45]" valueReference="3145" description="Lateral position y_45 across the rail head (rail profile frame) of wear_depth[45] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.018000000000000002"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="rail[1].wear_depth[45]" valueReference="3445" description="Wear depth at y_45 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="rail[1].wear_y[46]" valueReference="3146" description="Lateral position y_46 across the rail head (rail profile frame) of wear_depth[46] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0175"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="rail[1].wear_depth[46]" valueReference="3446" description="Wear depth at y_46 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="rail[1].wear_y[47]" valueReference="3147" description="Lateral position y_47 across the rail head (rail profile frame) of wear_depth[47] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.017"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="rail[1].wear_depth[47]" valueReference="3447" description="Wear depth at y_47 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="rail[1].wear_y[48]" valueReference="3148" description="Lateral position y_48 across the rail head (rail profile frame) of wear_depth[48] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0165"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="rail[1].wear_depth[48]" valueReference="3448" description="Wear depth at y_48 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="rail[1].wear_y[49]" valueReference="3149" description="Lateral position y_49 across the rail head (rail profile frame) of wear_depth[49] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.016"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="rail[1].wear_depth[49]" valueReference="3449" description="Wear depth at y_49 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="rail[1].wear_y[50]" valueReference="3150" description="Lateral position y_50 across the rail head (rail profile frame) of wear_depth[50] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0155"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="rail[1].wear_depth[50]" valueReference="3450" description="Wear depth at y_50 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="rail[1].wear_y[51]" valueReference="3151" description="Lateral position y_51 across the rail head (rail profile frame) of wear_depth[51] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.015"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="rail[1].wear_depth[51]" valueReference="3451" description="Wear depth at y_51 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="rail[1].wear_y[52]" valueReference="3152" description="Lateral position y_52 across the rail head (rail profile frame) of wear_depth[52] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.014499999999999999"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="rail[1].wear_depth[52]" valueReference="3452" description="Wear depth at y_52 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="rail[1].wear_y[53]" valueReference="3153" description="Lateral position y_53 across the rail head (rail profile frame) of wear_depth[53] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.013999999999999999"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="rail[1].wear_depth[53]" valueReference="3453" description="Wear depth at y_53 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="rail[1].wear_y[54]" valueReference="3154" description="Lateral position y_54 across the rail head (rail profile frame) of wear_depth[54] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.013500000000000002"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="rail[1].wear_depth[54]" valueReference="3454" description="Wear depth at y_54 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="rail[1].wear_y[55]" valueReference="3155" description="Lateral position y_55 across the rail head (rail profile frame) of wear_depth[55] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.013000000000000001"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="rail[1].wear_depth[55]" valueReference="3455" description="Wear depth at y_55 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="rail[1].wear_y[56]" valueReference="3156" description="Lateral position y_56 across the rail head (rail profile frame) of wear_depth[56] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0125"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="rail[1].wear_depth[56]" valueReference="3456" description="Wear depth at y_56 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="rail[1].wear_y[57]" valueReference="3157" description="Lateral position y_57 across the rail head (rail profile frame) of wear_depth[57] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.012"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="rail[1].wear_depth[57]" valueReference="3457" description="Wear depth at y_57 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="rail[1].wear_y[58]" valueReference="3158" description="Lateral position y_58 across the rail head (rail profile frame) of wear_depth[58] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0115"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="rail[1].wear_depth[58]" valueReference="3458" description="Wear depth at y_58 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="rail[1].wear_y[59]" valueReference="3159" description="Lateral position y_59 across the rail head (rail profile frame) of wear_depth[59] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.011"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="rail[1].wear_depth[59]" valueReference="3459" description="Wear depth at y_59 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="rail[1].wear_y[60]" valueReference="3160" description="Lateral position y_60 across the rail head (rail profile frame) of wear_depth[60] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.010499999999999999"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="rail[1].wear_depth[60]" valueReference="3460" description="Wear depth at y_60 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="rail[1].wear_y[61]" valueReference="3161" description="Lateral position y_61 across the rail head (rail profile frame) of wear_depth[61] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.010000000000000002"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="rail[1].wear_depth[61]" valueReference="3461" description="Wear depth at y_61 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="rail[1].wear_y[62]" valueReference="3162" description="Lateral position y_62 across the rail head (rail profile frame) of wear_depth[62] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.009500000000000001"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="rail[1].wear_depth[62]" valueReference="3462" description="Wear depth at y_62 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="rail[1].wear_y[63]" valueReference="3163" description="Lateral position y_63 across the rail head (rail profile frame) of wear_depth[63] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.009000000000000001"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="rail[1].wear_depth[63]" valueReference="3463" description="Wear depth at y_63 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="rail[1].wear_y[64]" valueReference="3164" description="Lateral position y_64 across the rail head (rail profile frame) of wear_depth[64] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0085"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="rail[1].wear_depth[64]" valueReference="3464" description="Wear depth at y_64 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="rail[1].wear_y[65]" valueReference="3165" description="Lateral position y_65 across the rail head (rail profile frame) of wear_depth[65] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.008"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="rail[1].wear_depth[65]" valueReference="3465" description="Wear depth at y_65 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="rail[1].wear_y[66]" valueReference="3166" description="Lateral position y_66 across the rail head (rail profile frame) of wear_depth[66] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0075"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="rail[1].wear_depth[66]" valueReference="3466" description="Wear depth at y_66 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="rail[1].wear_y[67]" valueReference="3167" description="Lateral position y_67 across the rail head (rail profile frame) of wear_depth[67] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.006999999999999999"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="rail[1].wear_depth[67]" valueReference="3467" description="Wear depth at y_67 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="rail[1].wear_y[68]" valueReference="3168" description="Lateral position y_68 across the rail head (rail profile frame) of wear_depth[68] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.006499999999999999"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="rail[1].wear_depth[68]" valueReference="3468" description="Wear depth at y_68 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="rail[1].wear_y[69]" valueReference="3169" description="Lateral position y_69 across the rail head (rail profile frame) of wear_depth[69] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.005999999999999998"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="rail[1].wear_depth[69]" valueReference="3469" description="Wear depth at y_69 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="rail[1].wear_y[70]" valueReference="3170" description="Lateral position y_70 across the rail head (rail profile frame) of wear_depth[70] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.005499999999999998"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="rail[1].wear_depth[70]" valueReference="3470" description="Wear depth at y_70 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="rail[1].wear_y[71]" valueReference="3171" description="Lateral position y_71 across the rail head (rail profile frame) of wear_depth[71] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0049999999999999975"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="rail[1].wear_depth[71]" valueReference="3471" description="Wear depth at y_71 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="rail[1].wear_y[72]" valueReference="3172" description="Lateral position y_72 across the rail head (rail profile frame) of wear_depth[72] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.004499999999999997"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="rail[1].wear_depth[72]" valueReference="3472" description="Wear depth at y_72 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="rail[1].wear_y[73]" valueReference="3173" description="Lateral position y_73 across the rail head (rail profile frame) of wear_depth[73] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.003999999999999997"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="rail[1].wear_depth[73]" valueReference="3473" description="Wear depth at y_73 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="rail[1].wear_y[74]" valueReference="3174" description="Lateral position y_74 across the rail head (rail profile frame) of wear_depth[74] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.003500000000000003"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="rail[1].wear_depth[74]" valueReference="3474" description="Wear depth at y_74 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="rail[1].wear_y[75]" valueReference="3175" description="Lateral position y_75 across the rail head (rail profile frame) of wear_depth[75] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0030000000000000027"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="rail[1].wear_depth[75]" valueReference="3475" description="Wear depth at y_75 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="rail[1].wear_y[76]" valueReference="3176" description="Lateral position y_76 across the rail head (rail profile frame) of wear_depth[76] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0025000000000000022"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="rail[1].wear_depth[76]" valueReference="3476" description="Wear depth at y_76 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="rail[1].wear_y[77]" valueReference="3177" description="Lateral position y_77 across the rail head (rail profile frame) of wear_depth[77] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0020000000000000018"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="rail[1].wear_depth[77]" valueReference="3477" description="Wear depth at y_77 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="rail[1].wear_y[78]" valueReference="3178" description="Lateral position y_78 across the rail head (rail profile frame) of wear_depth[78] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0015000000000000013"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="rail[1].wear_depth[78]" valueReference="3478" description="Wear depth at y_78 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="rail[1].wear_y[79]" valueReference="3179" description="Lateral position y_79 across the rail head (rail profile frame) of wear_depth[79] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0010000000000000009"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="rail[1].wear_depth[79]" valueReference="3479" description="Wear depth at y_79 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="rail[1].wear_y[80]" valueReference="3180" description="Lateral position y_80 across the rail head (rail profile frame) of wear_depth[80] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0005000000000000004"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="rail[1].wear_depth[80]" valueReference="3480" description="Wear depth at y_80 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="rail[1].wear_y[81]" valueReference="3181" description="Lateral position y_81 across the rail head (rail profile frame) of wear_depth[81] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="rail[1].wear_depth[81]" valueReference="3481" description="Wear depth at y_81 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="rail[1].wear_y[82]" valueReference="3182" description="Lateral position y_82 across the rail head (rail profile frame) of wear_depth[82] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0005000000000000004"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="rail[1].wear_depth[82]" valueReference="3482" description="Wear depth at y_82 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="rail[1].wear_y[83]" valueReference="3183" description="Lateral position y_83 across the rail head (rail profile frame) of wear_depth[83] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0010000000000000009"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="rail[1].wear_depth[83]" valueReference="3483" description="Wear depth at y_83 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="rail[1].wear_y[84]" valueReference="3184" description="Lateral position y_84 across the rail head (rail profile frame) of wear_depth[84] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0015000000000000013"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="rail[1].wear_depth[84]" valueReference="3484" description="Wear depth at y_84 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="rail[1].wear_y[85]" valueReference="3185" description="Lateral position y_85 across the rail head (rail profile frame) of wear_depth[85] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0020000000000000018"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="rail[1].wear_depth[85]" valueReference="3485" description="Wear depth at y_85 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="rail[1].wear_y[86]" valueReference="3186" description="Lateral position y_86 across the rail head (rail profile frame) of wear_depth[86] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0025000000000000022"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="rail[1].wear_depth[86]" valueReference="3486" description="Wear depth at y_86 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="rail[1].wear_y[87]" valueReference="3187" description="Lateral position y_87 across the rail head (rail profile frame) of wear_depth[87] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0030000000000000027"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="rail[1].wear_depth[87]" valueReference="3487" description="Wear depth at y_87 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="rail[1].wear_y[88]" valueReference="3188" description="Lateral position y_88 across the rail head (rail profile frame) of wear_depth[88] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.003500000000000003"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="rail[1].wear_depth[88]" valueReference="3488" description="Wear depth at y_88 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="rail[1].wear_y[89]" valueReference="3189" description="Lateral position y_89 across the rail head (rail profile frame) of wear_depth[89] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.003999999999999997"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="rail[1].wear_depth[89]" valueReference="3489" description="Wear depth at y_89 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="rail[1].wear_y[90]" valueReference="3190" description="Lateral position y_90 across the rail head (rail profile frame) of wear_depth[90] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004499999999999997"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="rail[1].wear_depth[90]" valueReference="3490" description="Wear depth at y_90 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="rail[1].wear_y[91]" valueReference="3191" description="Lateral position y_91 across the rail head (rail profile frame) of wear_depth[91] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0049999999999999975"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="rail[1].wear_depth[91]" valueReference="3491" description="Wear depth at y_91 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="rail[1].wear_y[92]" valueReference="3192" description="Lateral position y_92 across the rail head (rail profile frame) of wear_depth[92] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005499999999999998"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="rail[1].wear_depth[92]" valueReference="3492" description="Wear depth at y_92 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="rail[1].wear_y[93]" valueReference="3193" description="Lateral position y_93 across the rail head (rail profile frame) of wear_depth[93] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005999999999999998"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="rail[1].wear_depth[93]" valueReference="3493" description="Wear depth at y_93 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="rail[1].wear_y[94]" valueReference="3194" description="Lateral position y_94 across the rail head (rail profile frame) of wear_depth[94] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006499999999999999"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="rail[1].wear_depth[94]" valueReference="3494" description="Wear depth at y_94 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="rail[1].wear_y[95]" valueReference="3195" description="Lateral position y_95 across the rail head (rail profile frame) of wear_depth[95] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006999999999999999"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="rail[1].wear_depth[95]" valueReference="3495" description="Wear depth at y_95 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="rail[1].wear_y[96]" valueReference="3196" description="Lateral position y_96 across the rail head (rail profile frame) of wear_depth[96] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0075"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="rail[1].wear_depth[96]" valueReference="3496" description="Wear depth at y_96 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="rail[1].wear_y[97]" valueReference="3197" description="Lateral position y_97 across the rail head (rail profile frame) of wear_depth[97] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.008"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="rail[1].wear_depth[97]" valueReference="3497" description="Wear depth at y_97 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="rail[1].wear_y[98]" valueReference="3198" description="Lateral position y_98 across the rail head (rail profile frame) of wear_depth[98] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0085"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="rail[1].wear_depth[98]" valueReference="3498" description="Wear depth at y_98 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="rail[1].wear_y[99]" valueReference="3199" description="Lateral position y_99 across the rail head (rail profile frame) of wear_depth[99] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.009000000000000001"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="rail[1].wear_depth[99]" valueReference="3499" description="Wear depth at y_99 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="rail[1].wear_y[100]" valueReference="3200" description="Lateral position y_100 across the rail head (rail profile frame) of wear_depth[100] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.009500000000000001"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="rail[1].wear_depth[100]" valueReference="3500" description="Wear depth at y_100 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="rail[1].wear_y[101]" valueReference="3201" description="Lateral position y_101 across the rail head (rail profile frame) of wear_depth[101] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.010000000000000002"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="rail[1].wear_depth[101]" valueReference="3501" description="Wear depth at y_101 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="rail[1].wear_y[102]" valueReference="3202" description="Lateral position y_102 across the rail head (rail profile frame) of wear_depth[102] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.010500000000000002"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="rail[1].wear_depth[102]" valueReference="3502" description="Wear depth at y_102 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="rail[1].wear_y[103]" valueReference="3203" description="Lateral position y_103 across the rail head (rail profile frame) of wear_depth[103] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.011000000000000003"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="rail[1].wear_depth[103]" valueReference="3503" description="Wear depth at y_103 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="rail[1].wear_y[104]" valueReference="3204" description="Lateral position y_104 across the rail head (rail profile frame) of wear_depth[104] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.011500000000000003"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="rail[1].wear_depth[104]" valueReference="3504" description="Wear depth at y_104 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="rail[1].wear_y[105]" valueReference="3205" description="Lateral position y_105 across the rail head (rail profile frame) of wear_depth[105] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.012000000000000004"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="rail[1].wear_depth[105]" valueReference="3505" description="Wear depth at y_105 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="rail[1].wear_y[106]" valueReference="3206" description="Lateral position y_106 across the rail head (rail profile frame) of wear_depth[106] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.012499999999999997"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="rail[1].wear_depth[106]" valueReference="3506" description="Wear depth at y_106 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="rail[1].wear_y[107]" valueReference="3207" description="Lateral position y_107 across the rail head (rail profile frame) of wear_depth[107] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.012999999999999998"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="rail[1].wear_depth[107]" valueReference="3507" description="Wear depth at y_107 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="rail[1].wear_y[108]" valueReference="3208" description="Lateral position y_108 across the rail head (rail profile frame) of wear_depth[108] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.013499999999999998"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="rail[1].wear_depth[108]" valueReference="3508" description="Wear depth at y_108 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="rail[1].wear_y[109]" valueReference="3209" description="Lateral position y_109 across the rail head (rail profile frame) of wear_depth[109] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.013999999999999999"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="rail[1].wear_depth[109]" valueReference="3509" description="Wear depth at y_109 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="rail[1].wear_y[110]" valueReference="3210" description="Lateral position y_110 across the rail head (rail profile frame) of wear_depth[110] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.014499999999999999"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="rail[1].wear_depth[110]" valueReference="3510" description="Wear depth at y_110 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="rail[1].wear_y[111]" valueReference="3211" description="Lateral position y_111 across the rail head (rail profile frame) of wear_depth[111] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.015"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="rail[1].wear_depth[111]" valueReference="3511" description="Wear depth at y_111 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="rail[1].wear_y[112]" valueReference="3212" description="Lateral position y_112 across the rail head (rail profile frame) of wear_depth[112] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0155"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="rail[1].wear_depth[112]" valueReference="3512" description="Wear depth at y_112 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="rail[1].wear_y[113]" valueReference="3213" description="Lateral position y_113 across the rail head (rail profile frame) of wear_depth[113] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.016"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="rail[1].wear_depth[113]" valueReference="3513" description="Wear depth at y_113 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="rail[1].wear_y[114]" valueReference="3214" description="Lateral position y_114 across the rail head (rail profile frame) of wear_depth[114] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0165"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="rail[1].wear_depth[114]" valueReference="3514" description="Wear depth at y_114 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="rail[1].wear_y[115]" valueReference="3215" description="Lateral position y_115 across the rail head (rail profile frame) of wear_depth[115] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.017"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="rail[1].wear_depth[115]" valueReference="3515" description="Wear depth at y_115 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="rail[1].wear_y[116]" valueReference="3216" description="Lateral position y_116 across the rail head (rail profile frame) of wear_depth[116] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0175"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="rail[1].wear_depth[116]" valueReference="3516" description="Wear depth at y_116 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="rail[1].wear_y[117]" valueReference="3217" description="Lateral position y_117 across the rail head (rail profile frame) of wear_depth[117] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.018000000000000002"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="rail[1].wear_depth[117]" valueReference="3517" description="Wear depth at y_117 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="rail[1].wear_y[118]" valueReference="3218" description="Lateral position y_118 across the rail head (rail profile frame) of wear_depth[118] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.018500000000000003"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="rail[1].wear_depth[118]" valueReference="3518" description="Wear depth at y_118 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="rail[1].wear_y[119]" valueReference="3219" description="Lateral position y_119 across the rail head (rail profile frame) of wear_depth[119] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.019000000000000003"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="rail[1].wear_depth[119]" valueReference="3519" description="Wear depth at y_119 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="rail[1].wear_y[120]" valueReference="3220" description="Lateral position y_120 across the rail head (rail profile frame) of wear_depth[120] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.019500000000000003"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="rail[1].wear_depth[120]" valueReference="3520" description="Wear depth at y_120 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="rail[1].wear_y[121]" valueReference="3221" description="Lateral position y_121 across the rail head (rail profile frame) of wear_depth[121] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.019999999999999997"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="rail[1].wear_depth[121]" valueReference="3521" description="Wear depth at y_121 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="rail[1].wear_y[122]" valueReference="3222" description="Lateral position y_122 across the rail head (rail profile frame) of wear_depth[122] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.020499999999999997"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="rail[1].wear_depth[122]" valueReference="3522" description="Wear depth at y_122 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="rail[1].wear_y[123]" valueReference="3223" description="Lateral position y_123 across the rail head (rail profile frame) of wear_depth[123] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.020999999999999998"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="rail[1].wear_depth[123]" valueReference="3523" description="Wear depth at y_123 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="rail[1].wear_y[124]" valueReference="3224" description="Lateral position y_124 across the rail head (rail profile frame) of wear_depth[124] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0215"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="rail[1].wear_depth[124]" valueReference="3524" description="Wear depth at y_124 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="rail[1].wear_y[125]" valueReference="3225" description="Lateral position y_125 across the rail head (rail profile frame) of wear_depth[125] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.022"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="rail[1].wear_depth[125]" valueReference="3525" description="Wear depth at y_125 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="rail[1].wear_y[126]" valueReference="3226" description="Lateral position y_126 across the rail head (rail profile frame) of wear_depth[126] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0225"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="rail[1].wear_depth[126]" valueReference="3526" description="Wear depth at y_126 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="rail[1].wear_y[127]" valueReference="3227" description="Lateral position y_127 across the rail head (rail profile frame) of wear_depth[127] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.023"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="rail[1].wear_depth[127]" valueReference="3527" description="Wear depth at y_127 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="rail[1].wear_y[128]" valueReference="3228" description="Lateral position y_128 across the rail head (rail profile frame) of wear_depth[128] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0235"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="rail[1].wear_depth[128]" valueReference="3528" description="Wear depth at y_128 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="rail[1].wear_y[129]" valueReference="3229" description="Lateral position y_129 across the rail head (rail profile frame) of wear_depth[129] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.024"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="rail[1].wear_depth[129]" valueReference="3529" description="Wear depth at y_129 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="rail[1].wear_y[130]" valueReference="3230" description="Lateral position y_130 across the rail head (rail profile frame) of wear_depth[130] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0245"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="rail[1].wear_depth[130]" valueReference="3530" description="Wear depth at y_130 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="rail[1].wear_y[131]" valueReference="3231" description="Lateral position y_131 across the rail head (rail profile frame) of wear_depth[131] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.025"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="rail[1].wear_depth[131]" valueReference="3531" description="Wear depth at y_131 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="rail[1].wear_y[132]" valueReference="3232" description="Lateral position y_132 across the rail head (rail profile frame) of wear_depth[132] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.025500000000000002"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="rail[1].wear_depth[132]" valueReference="3532" description="Wear depth at y_132 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="rail[1].wear_y[133]" valueReference="3233" description="Lateral position y_133 across the rail head (rail profile frame) of wear_depth[133] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.026000000000000002"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="rail[1].wear_depth[133]" valueReference="3533" description="Wear depth at y_133 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="rail[1].wear_y[134]" valueReference="3234" description="Lateral position y_134 across the rail head (rail profile frame) of wear_depth[134] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.026500000000000003"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="rail[1].wear_depth[134]" valueReference="3534" description="Wear depth at y_134 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="rail[1].wear_y[135]" valueReference="3235" description="Lateral position y_135 across the rail head (rail profile frame) of wear_depth[135] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.027000000000000003"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="rail[1].wear_depth[135]" valueReference="3535" description="Wear depth at y_135 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="rail[1].wear_y[136]" valueReference="3236" description="Lateral position y_136 across the rail head (rail profile frame) of wear_depth[136] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.027500000000000004"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="rail[1].wear_depth[136]" valueReference="3536" description="Wear depth at y_136 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="rail[1].wear_y[137]" valueReference="3237" description="Lateral position y_137 across the rail head (rail profile frame) of wear_depth[137] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.028000000000000004"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="rail[1].wear_depth[137]" valueReference="3537" description="Wear depth at y_137 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="rail[1].wear_y[138]" valueReference="3238" description="Lateral position y_138 across the rail head (rail profile frame) of wear_depth[138] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.028500000000000004"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="rail[1].wear_depth[138]" valueReference="3538" description="Wear depth at y_138 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="rail[1].wear_y[139]" valueReference="3239" description="Lateral position y_139 across the rail head (rail profile frame) of wear_depth[139] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.029000000000000005"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="rail[1].wear_depth[139]" valueReference="3539" description="Wear depth at y_139 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="rail[1].wear_y[140]" valueReference="3240" description="Lateral position y_140 across the rail head (rail profile frame) of wear_depth[140] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.029500000000000005"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="rail[1].wear_depth[140]" valueReference="3540" description="Wear depth at y_140 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="rail[1].wear_y[141]" valueReference="3241" description="Lateral position y_141 across the rail head (rail profile frame) of wear_depth[141] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.030000000000000006"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="rail[1].wear_depth[141]" valueReference="3541" description="Wear depth at y_141 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="rail[1].wear_y[142]" valueReference="3242" description="Lateral position y_142 across the rail head (rail profile frame) of wear_depth[142] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.030500000000000006"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="rail[1].wear_depth[142]" valueReference="3542" description="Wear depth at y_142 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="rail[1].wear_y[143]" valueReference="3243" description="Lateral position y_143 across the rail head (rail profile frame) of wear_depth[143] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.031000000000000007"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="rail[1].wear_depth[143]" valueReference="3543" description="Wear depth at y_143 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="rail[1].wear_y[144]" valueReference="3244" description="Lateral position y_144 across the rail head (rail profile frame) of wear_depth[144] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03150000000000001"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="rail[1].wear_depth[144]" valueReference="3544" description="Wear depth at y_144 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="rail[1].wear_y[145]" valueReference="3245" description="Lateral position y_145 across the rail head (rail profile frame) of wear_depth[145] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03200000000000001"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="rail[1].wear_depth[145]" valueReference="3545" description="Wear depth at y_145 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="rail[1].wear_y[146]" valueReference="3246" description="Lateral position y_146 across the rail head (rail profile frame) of wear_depth[146] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.032499999999999994"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="rail[1].wear_depth[146]" valueReference="3546" description="Wear depth at y_146 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="rail[1].wear_y[147]" valueReference="3247" description="Lateral position y_147 across the rail head (rail profile frame) of wear_depth[147] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.032999999999999995"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="rail[1].wear_depth[147]" valueReference="3547" description="Wear depth at y_147 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="rail[1].wear_y[148]" valueReference="3248" description="Lateral position y_148 across the rail head (rail profile frame) of wear_depth[148] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.033499999999999995"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="rail[1].wear_depth[148]" valueReference="3548" description="Wear depth at y_148 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="rail[1].wear_y[149]" valueReference="3249" description="Lateral position y_149 across the rail head (rail profile frame) of wear_depth[149] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.033999999999999996"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="rail[1].wear_depth[149]" valueReference="3549" description="Wear depth at y_149 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="rail[1].wear_y[150]" valueReference="3250" description="Lateral position y_150 across the rail head (rail profile frame) of wear_depth[150] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.034499999999999996"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="rail[1].wear_depth[150]" valueReference="3550" description="Wear depth at y_150 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="rail[1].wear_y[151]" valueReference="3251" description="Lateral position y_151 across the rail head (rail profile frame) of wear_depth[151] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.034999999999999996"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="rail[1].wear_depth[151]" valueReference="3551" description="Wear depth at y_151 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="rail[1].wear_y[152]" valueReference="3252" description="Lateral position y_152 across the rail head (rail profile frame) of wear_depth[152] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0355"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="rail[1].wear_depth[152]" valueReference="3552" description="Wear depth at y_152 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="rail[1].wear_y[153]" valueReference="3253" description="Lateral position y_153 across the rail head (rail profile frame) of wear_depth[153] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.036"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="rail[1].wear_depth[153]" valueReference="3553" description="Wear depth at y_153 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="rail[1].wear_y[154]" valueReference="3254" description="Lateral position y_154 across the rail head (rail profile frame) of wear_depth[154] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0365"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="rail[1].wear_depth[154]" valueReference="3554" description="Wear depth at y_154 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="rail[1].wear_y[155]" valueReference="3255" description="Lateral position y_155 across the rail head (rail profile frame) of wear_depth[155] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.037"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="rail[1].wear_depth[155]" valueReference="3555" description="Wear depth at y_155 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="rail[1].wear_y[156]" valueReference="3256" description="Lateral position y_156 across the rail head (rail profile frame) of wear_depth[156] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0375"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="rail[1].wear_depth[156]" valueReference="3556" description="Wear depth at y_156 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="rail[1].wear_y[157]" valueReference="3257" description="Lateral position y_157 across the rail head (rail profile frame) of wear_depth[157] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.038"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="rail[1].wear_depth[157]" valueReference="3557" description="Wear depth at y_157 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="rail[1].wear_y[158]" valueReference="3258" description="Lateral position y_158 across the rail head (rail profile frame) of wear_depth[158] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0385"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="rail[1].wear_depth[158]" valueReference="3558" description="Wear depth at y_158 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="rail[1].wear_y[159]" valueReference="3259" description="Lateral position y_159 across the rail head (rail profile frame) of wear_depth[159] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.039"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="rail[1].wear_depth[159]" valueReference="3559" description="Wear depth at y_159 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="rail[1].wear_y[160]" valueReference="3260" description="Lateral position y_160 across the rail head (rail profile frame) of wear_depth[160] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0395"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="rail[1].wear_depth[160]" valueReference="3560" description="Wear depth at y_160 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="rail[1].wear_y[161]" valueReference="3261" description="Lateral position y_161 across the rail head (rail profile frame) of wear_depth[161] (rail 1, left, high)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="rail[1].wear_depth[161]" valueReference="3561" description="Wear depth at y_161 across the head at the analysis section, cumulative with the current pass so far (rail 1, left, high)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="rail[2].worn_area" valueReference="4001" description="Worn area of the rail head at the analysis section (m3 per m of rail), cumulative over the passes with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="rail[2].cumulative_wear_volume" valueReference="4002" description="Wear volume of the whole mapped rail, cumulative over the passes with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="mm3"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="rail[2].max_wear_depth" valueReference="4003" description="Largest wear depth across the head at the analysis section, with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="rail[2].wear_y[1]" valueReference="4101" description="Lateral position y_1 across the rail head (rail profile frame) of wear_depth[1] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.04"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="rail[2].wear_depth[1]" valueReference="4401" description="Wear depth at y_1 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="rail[2].wear_y[2]" valueReference="4102" description="Lateral position y_2 across the rail head (rail profile frame) of wear_depth[2] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0395"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="rail[2].wear_depth[2]" valueReference="4402" description="Wear depth at y_2 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="rail[2].wear_y[3]" valueReference="4103" description="Lateral position y_3 across the rail head (rail profile frame) of wear_depth[3] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.039"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="rail[2].wear_depth[3]" valueReference="4403" description="Wear depth at y_3 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="rail[2].wear_y[4]" valueReference="4104" description="Lateral position y_4 across the rail head (rail profile frame) of wear_depth[4] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0385"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="rail[2].wear_depth[4]" valueReference="4404" description="Wear depth at y_4 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="rail[2].wear_y[5]" valueReference="4105" description="Lateral position y_5 across the rail head (rail profile frame) of wear_depth[5] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.038"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="rail[2].wear_depth[5]" valueReference="4405" description="Wear depth at y_5 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="rail[2].wear_y[6]" valueReference="4106" description="Lateral position y_6 across the rail head (rail profile frame) of wear_depth[6] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0375"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="rail[2].wear_depth[6]" valueReference="4406" description="Wear depth at y_6 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="rail[2].wear_y[7]" valueReference="4107" description="Lateral position y_7 across the rail head (rail profile frame) of wear_depth[7] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.037"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="rail[2].wear_depth[7]" valueReference="4407" description="Wear depth at y_7 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="rail[2].wear_y[8]" valueReference="4108" description="Lateral position y_8 across the rail head (rail profile frame) of wear_depth[8] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0365"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="rail[2].wear_depth[8]" valueReference="4408" description="Wear depth at y_8 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="rail[2].wear_y[9]" valueReference="4109" description="Lateral position y_9 across the rail head (rail profile frame) of wear_depth[9] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.036000000000000004"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="rail[2].wear_depth[9]" valueReference="4409" description="Wear depth at y_9 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="rail[2].wear_y[10]" valueReference="4110" description="Lateral position y_10 across the rail head (rail profile frame) of wear_depth[10] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.035500000000000004"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="rail[2].wear_depth[10]" valueReference="4410" description="Wear depth at y_10 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="rail[2].wear_y[11]" valueReference="4111" description="Lateral position y_11 across the rail head (rail profile frame) of wear_depth[11] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.035"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="rail[2].wear_depth[11]" valueReference="4411" description="Wear depth at y_11 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="rail[2].wear_y[12]" valueReference="4112" description="Lateral position y_12 across the rail head (rail profile frame) of wear_depth[12] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0345"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="rail[2].wear_depth[12]" valueReference="4412" description="Wear depth at y_12 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="rail[2].wear_y[13]" valueReference="4113" description="Lateral position y_13 across the rail head (rail profile frame) of wear_depth[13] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.034"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="rail[2].wear_depth[13]" valueReference="4413" description="Wear depth at y_13 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="rail[2].wear_y[14]" valueReference="4114" description="Lateral position y_14 across the rail head (rail profile frame) of wear_depth[14] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0335"/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="rail[2].wear_depth[14]" valueReference="4414" description="Wear depth at y_14 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="rail[2].wear_y[15]" valueReference="4115" description="Lateral position y_15 across the rail head (rail profile frame) of wear_depth[15] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.033"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="rail[2].wear_depth[15]" valueReference="4415" description="Wear depth at y_15 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="rail[2].wear_y[16]" valueReference="4116" description="Lateral position y_16 across the rail head (rail profile frame) of wear_depth[16] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0325"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="rail[2].wear_depth[16]" valueReference="4416" description="Wear depth at y_16 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="rail[2].wear_y[17]" valueReference="4117" description="Lateral position y_17 across the rail head (rail profile frame) of wear_depth[17] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.032"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="rail[2].wear_depth[17]" valueReference="4417" description="Wear depth at y_17 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="rail[2].wear_y[18]" valueReference="4118" description="Lateral position y_18 across the rail head (rail profile frame) of wear_depth[18] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0315"/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="rail[2].wear_depth[18]" valueReference="4418" description="Wear depth at y_18 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="rail[2].wear_y[19]" valueReference="4119" description="Lateral position y_19 across the rail head (rail profile frame) of wear_depth[19] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.031"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="rail[2].wear_depth[19]" valueReference="4419" description="Wear depth at y_19 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="rail[2].wear_y[20]" valueReference="4120" description="Lateral position y_20 across the rail head (rail profile frame) of wear_depth[20] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0305"/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="rail[2].wear_depth[20]" valueReference="4420" description="Wear depth at y_20 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="rail[2].wear_y[21]" valueReference="4121" description="Lateral position y_21 across the rail head (rail profile frame) of wear_depth[21] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.03"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="rail[2].wear_depth[21]" valueReference="4421" description="Wear depth at y_21 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="rail[2].wear_y[22]" valueReference="4122" description="Lateral position y_22 across the rail head (rail profile frame) of wear_depth[22] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0295"/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="rail[2].wear_depth[22]" valueReference="4422" description="Wear depth at y_22 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="rail[2].wear_y[23]" valueReference="4123" description="Lateral position y_23 across the rail head (rail profile frame) of wear_depth[23] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.029"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="rail[2].wear_depth[23]" valueReference="4423" description="Wear depth at y_23 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="rail[2].wear_y[24]" valueReference="4124" description="Lateral position y_24 across the rail head (rail profile frame) of wear_depth[24] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0285"/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="rail[2].wear_depth[24]" valueReference="4424" description="Wear depth at y_24 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="rail[2].wear_y[25]" valueReference="4125" description="Lateral position y_25 across the rail head (rail profile frame) of wear_depth[25] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.028"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="rail[2].wear_depth[25]" valueReference="4425" description="Wear depth at y_25 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="rail[2].wear_y[26]" valueReference="4126" description="Lateral position y_26 across the rail head (rail profile frame) of wear_depth[26] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0275"/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="rail[2].wear_depth[26]" valueReference="4426" description="Wear depth at y_26 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="rail[2].wear_y[27]" valueReference="4127" description="Lateral position y_27 across the rail head (rail profile frame) of wear_depth[27] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.027"/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="rail[2].wear_depth[27]" valueReference="4427" description="Wear depth at y_27 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="rail[2].wear_y[28]" valueReference="4128" description="Lateral position y_28 across the rail head (rail profile frame) of wear_depth[28] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.026500000000000003"/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="rail[2].wear_depth[28]" valueReference="4428" description="Wear depth at y_28 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="rail[2].wear_y[29]" valueReference="4129" description="Lateral position y_29 across the rail head (rail profile frame) of wear_depth[29] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.026000000000000002"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="rail[2].wear_depth[29]" valueReference="4429" description="Wear depth at y_29 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="rail[2].wear_y[30]" valueReference="4130" description="Lateral position y_30 across the rail head (rail profile frame) of wear_depth[30] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.025500000000000002"/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="rail[2].wear_depth[30]" valueReference="4430" description="Wear depth at y_30 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="rail[2].wear_y[31]" valueReference="4131" description="Lateral position y_31 across the rail head (rail profile frame) of wear_depth[31] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.025"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="rail[2].wear_depth[31]" valueReference="4431" description="Wear depth at y_31 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="rail[2].wear_y[32]" valueReference="4132" description="Lateral position y_32 across the rail head (rail profile frame) of wear_depth[32] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0245"/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="rail[2].wear_depth[32]" valueReference="4432" description="Wear depth at y_32 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="rail[2].wear_y[33]" valueReference="4133" description="Lateral position y_33 across the rail head (rail profile frame) of wear_depth[33] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.024"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="rail[2].wear_depth[33]" valueReference="4433" description="Wear depth at y_33 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="rail[2].wear_y[34]" valueReference="4134" description="Lateral position y_34 across the rail head (rail profile frame) of wear_depth[34] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0235"/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="rail[2].wear_depth[34]" valueReference="4434" description="Wear depth at y_34 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="rail[2].wear_y[35]" valueReference="4135" description="Lateral position y_35 across the rail head (rail profile frame) of wear_depth[35] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.023"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="rail[2].wear_depth[35]" valueReference="4435" description="Wear depth at y_35 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="rail[2].wear_y[36]" valueReference="4136" description="Lateral position y_36 across the rail head (rail profile frame) of wear_depth[36] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0225"/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="rail[2].wear_depth[36]" valueReference="4436" description="Wear depth at y_36 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="rail[2].wear_y[37]" valueReference="4137" description="Lateral position y_37 across the rail head (rail profile frame) of wear_depth[37] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.022"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="rail[2].wear_depth[37]" valueReference="4437" description="Wear depth at y_37 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="rail[2].wear_y[38]" valueReference="4138" description="Lateral position y_38 across the rail head (rail profile frame) of wear_depth[38] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.021500000000000002"/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="rail[2].wear_depth[38]" valueReference="4438" description="Wear depth at y_38 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="rail[2].wear_y[39]" valueReference="4139" description="Lateral position y_39 across the rail head (rail profile frame) of wear_depth[39] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.021"/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="rail[2].wear_depth[39]" valueReference="4439" description="Wear depth at y_39 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="rail[2].wear_y[40]" valueReference="4140" description="Lateral position y_40 across the rail head (rail profile frame) of wear_depth[40] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0205"/>
    </ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="rail[2].wear_depth[40]" valueReference="4440" description="Wear depth at y_40 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="rail[2].wear_y[41]" valueReference="4141" description="Lateral position y_41 across the rail head (rail profile frame) of wear_depth[41] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.02"/>
    </ScalarVariable>
    <!-- index 604 -->
    <ScalarVariable name="rail[2].wear_depth[41]" valueReference="4441" description="Wear depth at y_41 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 605 -->
    <ScalarVariable name="rail[2].wear_y[42]" valueReference="4142" description="Lateral position y_42 across the rail head (rail profile frame) of wear_depth[42] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0195"/>
    </ScalarVariable>
    <!-- index 606 -->
    <ScalarVariable name="rail[2].wear_depth[42]" valueReference="4442" description="Wear depth at y_42 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 607 -->
    <ScalarVariable name="rail[2].wear_y[43]" valueReference="4143" description="Lateral position y_43 across the rail head (rail profile frame) of wear_depth[43] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.019"/>
    </ScalarVariable>
    <!-- index 608 -->
    <ScalarVariable name="rail[2].wear_depth[43]" valueReference="4443" description="Wear depth at y_43 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 609 -->
    <ScalarVariable name="rail[2].wear_y[44]" valueReference="4144" description="Lateral position y_44 across the rail head (rail profile frame) of wear_depth[44] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0185"/>
    </ScalarVariable>
    <!-- index 610 -->
    <ScalarVariable name="rail[2].wear_depth[44]" valueReference="4444" description="Wear depth at y_44 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 611 -->
    <ScalarVariable name="rail[2].wear_y[45]" valueReference="4145" description="Lateral position y_45 across the rail head (rail profile frame) of wear_depth[45] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.018000000000000002"/>
    </ScalarVariable>
    <!-- index 612 -->
    <ScalarVariable name="rail[2].wear_depth[45]" valueReference="4445" description="Wear depth at y_45 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 613 -->
    <ScalarVariable name="rail[2].wear_y[46]" valueReference="4146" description="Lateral position y_46 across the rail head (rail profile frame) of wear_depth[46] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0175"/>
    </ScalarVariable>
    <!-- index 614 -->
    <ScalarVariable name="rail[2].wear_depth[46]" valueReference="4446" description="Wear depth at y_46 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 615 -->
    <ScalarVariable name="rail[2].wear_y[47]" valueReference="4147" description="Lateral position y_47 across the rail head (rail profile frame) of wear_depth[47] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.017"/>
    </ScalarVariable>
    <!-- index 616 -->
    <ScalarVariable name="rail[2].wear_depth[47]" valueReference="4447" description="Wear depth at y_47 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 617 -->
    <ScalarVariable name="rail[2].wear_y[48]" valueReference="4148" description="Lateral position y_48 across the rail head (rail profile frame) of wear_depth[48] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0165"/>
    </ScalarVariable>
    <!-- index 618 -->
    <ScalarVariable name="rail[2].wear_depth[48]" valueReference="4448" description="Wear depth at y_48 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 619 -->
    <ScalarVariable name="rail[2].wear_y[49]" valueReference="4149" description="Lateral position y_49 across the rail head (rail profile frame) of wear_depth[49] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.016"/>
    </ScalarVariable>
    <!-- index 620 -->
    <ScalarVariable name="rail[2].wear_depth[49]" valueReference="4449" description="Wear depth at y_49 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 621 -->
    <ScalarVariable name="rail[2].wear_y[50]" valueReference="4150" description="Lateral position y_50 across the rail head (rail profile frame) of wear_depth[50] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0155"/>
    </ScalarVariable>
    <!-- index 622 -->
    <ScalarVariable name="rail[2].wear_depth[50]" valueReference="4450" description="Wear depth at y_50 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 623 -->
    <ScalarVariable name="rail[2].wear_y[51]" valueReference="4151" description="Lateral position y_51 across the rail head (rail profile frame) of wear_depth[51] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.015"/>
    </ScalarVariable>
    <!-- index 624 -->
    <ScalarVariable name="rail[2].wear_depth[51]" valueReference="4451" description="Wear depth at y_51 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 625 -->
    <ScalarVariable name="rail[2].wear_y[52]" valueReference="4152" description="Lateral position y_52 across the rail head (rail profile frame) of wear_depth[52] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.014499999999999999"/>
    </ScalarVariable>
    <!-- index 626 -->
    <ScalarVariable name="rail[2].wear_depth[52]" valueReference="4452" description="Wear depth at y_52 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 627 -->
    <ScalarVariable name="rail[2].wear_y[53]" valueReference="4153" description="Lateral position y_53 across the rail head (rail profile frame) of wear_depth[53] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.013999999999999999"/>
    </ScalarVariable>
    <!-- index 628 -->
    <ScalarVariable name="rail[2].wear_depth[53]" valueReference="4453" description="Wear depth at y_53 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 629 -->
    <ScalarVariable name="rail[2].wear_y[54]" valueReference="4154" description="Lateral position y_54 across the rail head (rail profile frame) of wear_depth[54] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.013500000000000002"/>
    </ScalarVariable>
    <!-- index 630 -->
    <ScalarVariable name="rail[2].wear_depth[54]" valueReference="4454" description="Wear depth at y_54 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 631 -->
    <ScalarVariable name="rail[2].wear_y[55]" valueReference="4155" description="Lateral position y_55 across the rail head (rail profile frame) of wear_depth[55] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.013000000000000001"/>
    </ScalarVariable>
    <!-- index 632 -->
    <ScalarVariable name="rail[2].wear_depth[55]" valueReference="4455" description="Wear depth at y_55 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 633 -->
    <ScalarVariable name="rail[2].wear_y[56]" valueReference="4156" description="Lateral position y_56 across the rail head (rail profile frame) of wear_depth[56] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0125"/>
    </ScalarVariable>
    <!-- index 634 -->
    <ScalarVariable name="rail[2].wear_depth[56]" valueReference="4456" description="Wear depth at y_56 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 635 -->
    <ScalarVariable name="rail[2].wear_y[57]" valueReference="4157" description="Lateral position y_57 across the rail head (rail profile frame) of wear_depth[57] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.012"/>
    </ScalarVariable>
    <!-- index 636 -->
    <ScalarVariable name="rail[2].wear_depth[57]" valueReference="4457" description="Wear depth at y_57 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 637 -->
    <ScalarVariable name="rail[2].wear_y[58]" valueReference="4158" description="Lateral position y_58 across the rail head (rail profile frame) of wear_depth[58] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0115"/>
    </ScalarVariable>
    <!-- index 638 -->
    <ScalarVariable name="rail[2].wear_depth[58]" valueReference="4458" description="Wear depth at y_58 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 639 -->
    <ScalarVariable name="rail[2].wear_y[59]" valueReference="4159" description="Lateral position y_59 across the rail head (rail profile frame) of wear_depth[59] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.011"/>
    </ScalarVariable>
    <!-- index 640 -->
    <ScalarVariable name="rail[2].wear_depth[59]" valueReference="4459" description="Wear depth at y_59 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 641 -->
    <ScalarVariable name="rail[2].wear_y[60]" valueReference="4160" description="Lateral position y_60 across the rail head (rail profile frame) of wear_depth[60] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.010499999999999999"/>
    </ScalarVariable>
    <!-- index 642 -->
    <ScalarVariable name="rail[2].wear_depth[60]" valueReference="4460" description="Wear depth at y_60 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 643 -->
    <ScalarVariable name="rail[2].wear_y[61]" valueReference="4161" description="Lateral position y_61 across the rail head (rail profile frame) of wear_depth[61] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.010000000000000002"/>
    </ScalarVariable>
    <!-- index 644 -->
    <ScalarVariable name="rail[2].wear_depth[61]" valueReference="4461" description="Wear depth at y_61 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 645 -->
    <ScalarVariable name="rail[2].wear_y[62]" valueReference="4162" description="Lateral position y_62 across the rail head (rail profile frame) of wear_depth[62] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.009500000000000001"/>
    </ScalarVariable>
    <!-- index 646 -->
    <ScalarVariable name="rail[2].wear_depth[62]" valueReference="4462" description="Wear depth at y_62 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 647 -->
    <ScalarVariable name="rail[2].wear_y[63]" valueReference="4163" description="Lateral position y_63 across the rail head (rail profile frame) of wear_depth[63] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.009000000000000001"/>
    </ScalarVariable>
    <!-- index 648 -->
    <ScalarVariable name="rail[2].wear_depth[63]" valueReference="4463" description="Wear depth at y_63 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 649 -->
    <ScalarVariable name="rail[2].wear_y[64]" valueReference="4164" description="Lateral position y_64 across the rail head (rail profile frame) of wear_depth[64] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0085"/>
    </ScalarVariable>
    <!-- index 650 -->
    <ScalarVariable name="rail[2].wear_depth[64]" valueReference="4464" description="Wear depth at y_64 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 651 -->
    <ScalarVariable name="rail[2].wear_y[65]" valueReference="4165" description="Lateral position y_65 across the rail head (rail profile frame) of wear_depth[65] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.008"/>
    </ScalarVariable>
    <!-- index 652 -->
    <ScalarVariable name="rail[2].wear_depth[65]" valueReference="4465" description="Wear depth at y_65 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 653 -->
    <ScalarVariable name="rail[2].wear_y[66]" valueReference="4166" description="Lateral position y_66 across the rail head (rail profile frame) of wear_depth[66] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0075"/>
    </ScalarVariable>
    <!-- index 654 -->
    <ScalarVariable name="rail[2].wear_depth[66]" valueReference="4466" description="Wear depth at y_66 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 655 -->
    <ScalarVariable name="rail[2].wear_y[67]" valueReference="4167" description="Lateral position y_67 across the rail head (rail profile frame) of wear_depth[67] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.006999999999999999"/>
    </ScalarVariable>
    <!-- index 656 -->
    <ScalarVariable name="rail[2].wear_depth[67]" valueReference="4467" description="Wear depth at y_67 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 657 -->
    <ScalarVariable name="rail[2].wear_y[68]" valueReference="4168" description="Lateral position y_68 across the rail head (rail profile frame) of wear_depth[68] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.006499999999999999"/>
    </ScalarVariable>
    <!-- index 658 -->
    <ScalarVariable name="rail[2].wear_depth[68]" valueReference="4468" description="Wear depth at y_68 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 659 -->
    <ScalarVariable name="rail[2].wear_y[69]" valueReference="4169" description="Lateral position y_69 across the rail head (rail profile frame) of wear_depth[69] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.005999999999999998"/>
    </ScalarVariable>
    <!-- index 660 -->
    <ScalarVariable name="rail[2].wear_depth[69]" valueReference="4469" description="Wear depth at y_69 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 661 -->
    <ScalarVariable name="rail[2].wear_y[70]" valueReference="4170" description="Lateral position y_70 across the rail head (rail profile frame) of wear_depth[70] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.005499999999999998"/>
    </ScalarVariable>
    <!-- index 662 -->
    <ScalarVariable name="rail[2].wear_depth[70]" valueReference="4470" description="Wear depth at y_70 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 663 -->
    <ScalarVariable name="rail[2].wear_y[71]" valueReference="4171" description="Lateral position y_71 across the rail head (rail profile frame) of wear_depth[71] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0049999999999999975"/>
    </ScalarVariable>
    <!-- index 664 -->
    <ScalarVariable name="rail[2].wear_depth[71]" valueReference="4471" description="Wear depth at y_71 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 665 -->
    <ScalarVariable name="rail[2].wear_y[72]" valueReference="4172" description="Lateral position y_72 across the rail head (rail profile frame) of wear_depth[72] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.004499999999999997"/>
    </ScalarVariable>
    <!-- index 666 -->
    <ScalarVariable name="rail[2].wear_depth[72]" valueReference="4472" description="Wear depth at y_72 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 667 -->
    <ScalarVariable name="rail[2].wear_y[73]" valueReference="4173" description="Lateral position y_73 across the rail head (rail profile frame) of wear_depth[73] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.003999999999999997"/>
    </ScalarVariable>
    <!-- index 668 -->
    <ScalarVariable name="rail[2].wear_depth[73]" valueReference="4473" description="Wear depth at y_73 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 669 -->
    <ScalarVariable name="rail[2].wear_y[74]" valueReference="4174" description="Lateral position y_74 across the rail head (rail profile frame) of wear_depth[74] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.003500000000000003"/>
    </ScalarVariable>
    <!-- index 670 -->
    <ScalarVariable name="rail[2].wear_depth[74]" valueReference="4474" description="Wear depth at y_74 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 671 -->
    <ScalarVariable name="rail[2].wear_y[75]" valueReference="4175" description="Lateral position y_75 across the rail head (rail profile frame) of wear_depth[75] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0030000000000000027"/>
    </ScalarVariable>
    <!-- index 672 -->
    <ScalarVariable name="rail[2].wear_depth[75]" valueReference="4475" description="Wear depth at y_75 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 673 -->
    <ScalarVariable name="rail[2].wear_y[76]" valueReference="4176" description="Lateral position y_76 across the rail head (rail profile frame) of wear_depth[76] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0025000000000000022"/>
    </ScalarVariable>
    <!-- index 674 -->
    <ScalarVariable name="rail[2].wear_depth[76]" valueReference="4476" description="Wear depth at y_76 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 675 -->
    <ScalarVariable name="rail[2].wear_y[77]" valueReference="4177" description="Lateral position y_77 across the rail head (rail profile frame) of wear_depth[77] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0020000000000000018"/>
    </ScalarVariable>
    <!-- index 676 -->
    <ScalarVariable name="rail[2].wear_depth[77]" valueReference="4477" description="Wear depth at y_77 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 677 -->
    <ScalarVariable name="rail[2].wear_y[78]" valueReference="4178" description="Lateral position y_78 across the rail head (rail profile frame) of wear_depth[78] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0015000000000000013"/>
    </ScalarVariable>
    <!-- index 678 -->
    <ScalarVariable name="rail[2].wear_depth[78]" valueReference="4478" description="Wear depth at y_78 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 679 -->
    <ScalarVariable name="rail[2].wear_y[79]" valueReference="4179" description="Lateral position y_79 across the rail head (rail profile frame) of wear_depth[79] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0010000000000000009"/>
    </ScalarVariable>
    <!-- index 680 -->
    <ScalarVariable name="rail[2].wear_depth[79]" valueReference="4479" description="Wear depth at y_79 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 681 -->
    <ScalarVariable name="rail[2].wear_y[80]" valueReference="4180" description="Lateral position y_80 across the rail head (rail profile frame) of wear_depth[80] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0005000000000000004"/>
    </ScalarVariable>
    <!-- index 682 -->
    <ScalarVariable name="rail[2].wear_depth[80]" valueReference="4480" description="Wear depth at y_80 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 683 -->
    <ScalarVariable name="rail[2].wear_y[81]" valueReference="4181" description="Lateral position y_81 across the rail head (rail profile frame) of wear_depth[81] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 684 -->
    <ScalarVariable name="rail[2].wear_depth[81]" valueReference="4481" description="Wear depth at y_81 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 685 -->
    <ScalarVariable name="rail[2].wear_y[82]" valueReference="4182" description="Lateral position y_82 across the rail head (rail profile frame) of wear_depth[82] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0005000000000000004"/>
    </ScalarVariable>
    <!-- index 686 -->
    <ScalarVariable name="rail[2].wear_depth[82]" valueReference="4482" description="Wear depth at y_82 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 687 -->
    <ScalarVariable name="rail[2].wear_y[83]" valueReference="4183" description="Lateral position y_83 across the rail head (rail profile frame) of wear_depth[83] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0010000000000000009"/>
    </ScalarVariable>
    <!-- index 688 -->
    <ScalarVariable name="rail[2].wear_depth[83]" valueReference="4483" description="Wear depth at y_83 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 689 -->
    <ScalarVariable name="rail[2].wear_y[84]" valueReference="4184" description="Lateral position y_84 across the rail head (rail profile frame) of wear_depth[84] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0015000000000000013"/>
    </ScalarVariable>
    <!-- index 690 -->
    <ScalarVariable name="rail[2].wear_depth[84]" valueReference="4484" description="Wear depth at y_84 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 691 -->
    <ScalarVariable name="rail[2].wear_y[85]" valueReference="4185" description="Lateral position y_85 across the rail head (rail profile frame) of wear_depth[85] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0020000000000000018"/>
    </ScalarVariable>
    <!-- index 692 -->
    <ScalarVariable name="rail[2].wear_depth[85]" valueReference="4485" description="Wear depth at y_85 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 693 -->
    <ScalarVariable name="rail[2].wear_y[86]" valueReference="4186" description="Lateral position y_86 across the rail head (rail profile frame) of wear_depth[86] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0025000000000000022"/>
    </ScalarVariable>
    <!-- index 694 -->
    <ScalarVariable name="rail[2].wear_depth[86]" valueReference="4486" description="Wear depth at y_86 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 695 -->
    <ScalarVariable name="rail[2].wear_y[87]" valueReference="4187" description="Lateral position y_87 across the rail head (rail profile frame) of wear_depth[87] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0030000000000000027"/>
    </ScalarVariable>
    <!-- index 696 -->
    <ScalarVariable name="rail[2].wear_depth[87]" valueReference="4487" description="Wear depth at y_87 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 697 -->
    <ScalarVariable name="rail[2].wear_y[88]" valueReference="4188" description="Lateral position y_88 across the rail head (rail profile frame) of wear_depth[88] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.003500000000000003"/>
    </ScalarVariable>
    <!-- index 698 -->
    <ScalarVariable name="rail[2].wear_depth[88]" valueReference="4488" description="Wear depth at y_88 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 699 -->
    <ScalarVariable name="rail[2].wear_y[89]" valueReference="4189" description="Lateral position y_89 across the rail head (rail profile frame) of wear_depth[89] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.003999999999999997"/>
    </ScalarVariable>
    <!-- index 700 -->
    <ScalarVariable name="rail[2].wear_depth[89]" valueReference="4489" description="Wear depth at y_89 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 701 -->
    <ScalarVariable name="rail[2].wear_y[90]" valueReference="4190" description="Lateral position y_90 across the rail head (rail profile frame) of wear_depth[90] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004499999999999997"/>
    </ScalarVariable>
    <!-- index 702 -->
    <ScalarVariable name="rail[2].wear_depth[90]" valueReference="4490" description="Wear depth at y_90 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 703 -->
    <ScalarVariable name="rail[2].wear_y[91]" valueReference="4191" description="Lateral position y_91 across the rail head (rail profile frame) of wear_depth[91] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0049999999999999975"/>
    </ScalarVariable>
    <!-- index 704 -->
    <ScalarVariable name="rail[2].wear_depth[91]" valueReference="4491" description="Wear depth at y_91 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 705 -->
    <ScalarVariable name="rail[2].wear_y[92]" valueReference="4192" description="Lateral position y_92 across the rail head (rail profile frame) of wear_depth[92] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005499999999999998"/>
    </ScalarVariable>
    <!-- index 706 -->
    <ScalarVariable name="rail[2].wear_depth[92]" valueReference="4492" description="Wear depth at y_92 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 707 -->
    <ScalarVariable name="rail[2].wear_y[93]" valueReference="4193" description="Lateral position y_93 across the rail head (rail profile frame) of wear_depth[93] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005999999999999998"/>
    </ScalarVariable>
    <!-- index 708 -->
    <ScalarVariable name="rail[2].wear_depth[93]" valueReference="4493" description="Wear depth at y_93 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 709 -->
    <ScalarVariable name="rail[2].wear_y[94]" valueReference="4194" description="Lateral position y_94 across the rail head (rail profile frame) of wear_depth[94] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006499999999999999"/>
    </ScalarVariable>
    <!-- index 710 -->
    <ScalarVariable name="rail[2].wear_depth[94]" valueReference="4494" description="Wear depth at y_94 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 711 -->
    <ScalarVariable name="rail[2].wear_y[95]" valueReference="4195" description="Lateral position y_95 across the rail head (rail profile frame) of wear_depth[95] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006999999999999999"/>
    </ScalarVariable>
    <!-- index 712 -->
    <ScalarVariable name="rail[2].wear_depth[95]" valueReference="4495" description="Wear depth at y_95 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 713 -->
    <ScalarVariable name="rail[2].wear_y[96]" valueReference="4196" description="Lateral position y_96 across the rail head (rail profile frame) of wear_depth[96] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0075"/>
    </ScalarVariable>
    <!-- index 714 -->
    <ScalarVariable name="rail[2].wear_depth[96]" valueReference="4496" description="Wear depth at y_96 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 715 -->
    <ScalarVariable name="rail[2].wear_y[97]" valueReference="4197" description="Lateral position y_97 across the rail head (rail profile frame) of wear_depth[97] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.008"/>
    </ScalarVariable>
    <!-- index 716 -->
    <ScalarVariable name="rail[2].wear_depth[97]" valueReference="4497" description="Wear depth at y_97 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 717 -->
    <ScalarVariable name="rail[2].wear_y[98]" valueReference="4198" description="Lateral position y_98 across the rail head (rail profile frame) of wear_depth[98] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0085"/>
    </ScalarVariable>
    <!-- index 718 -->
    <ScalarVariable name="rail[2].wear_depth[98]" valueReference="4498" description="Wear depth at y_98 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 719 -->
    <ScalarVariable name="rail[2].wear_y[99]" valueReference="4199" description="Lateral position y_99 across the rail head (rail profile frame) of wear_depth[99] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.009000000000000001"/>
    </ScalarVariable>
    <!-- index 720 -->
    <ScalarVariable name="rail[2].wear_depth[99]" valueReference="4499" description="Wear depth at y_99 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 721 -->
    <ScalarVariable name="rail[2].wear_y[100]" valueReference="4200" description="Lateral position y_100 across the rail head (rail profile frame) of wear_depth[100] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.009500000000000001"/>
    </ScalarVariable>
    <!-- index 722 -->
    <ScalarVariable name="rail[2].wear_depth[100]" valueReference="4500" description="Wear depth at y_100 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 723 -->
    <ScalarVariable name="rail[2].wear_y[101]" valueReference="4201" description="Lateral position y_101 across the rail head (rail profile frame) of wear_depth[101] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.010000000000000002"/>
    </ScalarVariable>
    <!-- index 724 -->
    <ScalarVariable name="rail[2].wear_depth[101]" valueReference="4501" description="Wear depth at y_101 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 725 -->
    <ScalarVariable name="rail[2].wear_y[102]" valueReference="4202" description="Lateral position y_102 across the rail head (rail profile frame) of wear_depth[102] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.010500000000000002"/>
    </ScalarVariable>
    <!-- index 726 -->
    <ScalarVariable name="rail[2].wear_depth[102]" valueReference="4502" description="Wear depth at y_102 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 727 -->
    <ScalarVariable name="rail[2].wear_y[103]" valueReference="4203" description="Lateral position y_103 across the rail head (rail profile frame) of wear_depth[103] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.011000000000000003"/>
    </ScalarVariable>
    <!-- index 728 -->
    <ScalarVariable name="rail[2].wear_depth[103]" valueReference="4503" description="Wear depth at y_103 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 729 -->
    <ScalarVariable name="rail[2].wear_y[104]" valueReference="4204" description="Lateral position y_104 across the rail head (rail profile frame) of wear_depth[104] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.011500000000000003"/>
    </ScalarVariable>
    <!-- index 730 -->
    <ScalarVariable name="rail[2].wear_depth[104]" valueReference="4504" description="Wear depth at y_104 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 731 -->
    <ScalarVariable name="rail[2].wear_y[105]" valueReference="4205" description="Lateral position y_105 across the rail head (rail profile frame) of wear_depth[105] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.012000000000000004"/>
    </ScalarVariable>
    <!-- index 732 -->
    <ScalarVariable name="rail[2].wear_depth[105]" valueReference="4505" description="Wear depth at y_105 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 733 -->
    <ScalarVariable name="rail[2].wear_y[106]" valueReference="4206" description="Lateral position y_106 across the rail head (rail profile frame) of wear_depth[106] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.012499999999999997"/>
    </ScalarVariable>
    <!-- index 734 -->
    <ScalarVariable name="rail[2].wear_depth[106]" valueReference="4506" description="Wear depth at y_106 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 735 -->
    <ScalarVariable name="rail[2].wear_y[107]" valueReference="4207" description="Lateral position y_107 across the rail head (rail profile frame) of wear_depth[107] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.012999999999999998"/>
    </ScalarVariable>
    <!-- index 736 -->
    <ScalarVariable name="rail[2].wear_depth[107]" valueReference="4507" description="Wear depth at y_107 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 737 -->
    <ScalarVariable name="rail[2].wear_y[108]" valueReference="4208" description="Lateral position y_108 across the rail head (rail profile frame) of wear_depth[108] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.013499999999999998"/>
    </ScalarVariable>
    <!-- index 738 -->
    <ScalarVariable name="rail[2].wear_depth[108]" valueReference="4508" description="Wear depth at y_108 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 739 -->
    <ScalarVariable name="rail[2].wear_y[109]" valueReference="4209" description="Lateral position y_109 across the rail head (rail profile frame) of wear_depth[109] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.013999999999999999"/>
    </ScalarVariable>
    <!-- index 740 -->
    <ScalarVariable name="rail[2].wear_depth[109]" valueReference="4509" description="Wear depth at y_109 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 741 -->
    <ScalarVariable name="rail[2].wear_y[110]" valueReference="4210" description="Lateral position y_110 across the rail head (rail profile frame) of wear_depth[110] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.014499999999999999"/>
    </ScalarVariable>
    <!-- index 742 -->
    <ScalarVariable name="rail[2].wear_depth[110]" valueReference="4510" description="Wear depth at y_110 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 743 -->
    <ScalarVariable name="rail[2].wear_y[111]" valueReference="4211" description="Lateral position y_111 across the rail head (rail profile frame) of wear_depth[111] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.015"/>
    </ScalarVariable>
    <!-- index 744 -->
    <ScalarVariable name="rail[2].wear_depth[111]" valueReference="4511" description="Wear depth at y_111 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 745 -->
    <ScalarVariable name="rail[2].wear_y[112]" valueReference="4212" description="Lateral position y_112 across the rail head (rail profile frame) of wear_depth[112] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0155"/>
    </ScalarVariable>
    <!-- index 746 -->
    <ScalarVariable name="rail[2].wear_depth[112]" valueReference="4512" description="Wear depth at y_112 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 747 -->
    <ScalarVariable name="rail[2].wear_y[113]" valueReference="4213" description="Lateral position y_113 across the rail head (rail profile frame) of wear_depth[113] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.016"/>
    </ScalarVariable>
    <!-- index 748 -->
    <ScalarVariable name="rail[2].wear_depth[113]" valueReference="4513" description="Wear depth at y_113 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 749 -->
    <ScalarVariable name="rail[2].wear_y[114]" valueReference="4214" description="Lateral position y_114 across the rail head (rail profile frame) of wear_depth[114] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0165"/>
    </ScalarVariable>
    <!-- index 750 -->
    <ScalarVariable name="rail[2].wear_depth[114]" valueReference="4514" description="Wear depth at y_114 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 751 -->
    <ScalarVariable name="rail[2].wear_y[115]" valueReference="4215" description="Lateral position y_115 across the rail head (rail profile frame) of wear_depth[115] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.017"/>
    </ScalarVariable>
    <!-- index 752 -->
    <ScalarVariable name="rail[2].wear_depth[115]" valueReference="4515" description="Wear depth at y_115 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 753 -->
    <ScalarVariable name="rail[2].wear_y[116]" valueReference="4216" description="Lateral position y_116 across the rail head (rail profile frame) of wear_depth[116] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0175"/>
    </ScalarVariable>
    <!-- index 754 -->
    <ScalarVariable name="rail[2].wear_depth[116]" valueReference="4516" description="Wear depth at y_116 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 755 -->
    <ScalarVariable name="rail[2].wear_y[117]" valueReference="4217" description="Lateral position y_117 across the rail head (rail profile frame) of wear_depth[117] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.018000000000000002"/>
    </ScalarVariable>
    <!-- index 756 -->
    <ScalarVariable name="rail[2].wear_depth[117]" valueReference="4517" description="Wear depth at y_117 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 757 -->
    <ScalarVariable name="rail[2].wear_y[118]" valueReference="4218" description="Lateral position y_118 across the rail head (rail profile frame) of wear_depth[118] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.018500000000000003"/>
    </ScalarVariable>
    <!-- index 758 -->
    <ScalarVariable name="rail[2].wear_depth[118]" valueReference="4518" description="Wear depth at y_118 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 759 -->
    <ScalarVariable name="rail[2].wear_y[119]" valueReference="4219" description="Lateral position y_119 across the rail head (rail profile frame) of wear_depth[119] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.019000000000000003"/>
    </ScalarVariable>
    <!-- index 760 -->
    <ScalarVariable name="rail[2].wear_depth[119]" valueReference="4519" description="Wear depth at y_119 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 761 -->
    <ScalarVariable name="rail[2].wear_y[120]" valueReference="4220" description="Lateral position y_120 across the rail head (rail profile frame) of wear_depth[120] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.019500000000000003"/>
    </ScalarVariable>
    <!-- index 762 -->
    <ScalarVariable name="rail[2].wear_depth[120]" valueReference="4520" description="Wear depth at y_120 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 763 -->
    <ScalarVariable name="rail[2].wear_y[121]" valueReference="4221" description="Lateral position y_121 across the rail head (rail profile frame) of wear_depth[121] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.019999999999999997"/>
    </ScalarVariable>
    <!-- index 764 -->
    <ScalarVariable name="rail[2].wear_depth[121]" valueReference="4521" description="Wear depth at y_121 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 765 -->
    <ScalarVariable name="rail[2].wear_y[122]" valueReference="4222" description="Lateral position y_122 across the rail head (rail profile frame) of wear_depth[122] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.020499999999999997"/>
    </ScalarVariable>
    <!-- index 766 -->
    <ScalarVariable name="rail[2].wear_depth[122]" valueReference="4522" description="Wear depth at y_122 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 767 -->
    <ScalarVariable name="rail[2].wear_y[123]" valueReference="4223" description="Lateral position y_123 across the rail head (rail profile frame) of wear_depth[123] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.020999999999999998"/>
    </ScalarVariable>
    <!-- index 768 -->
    <ScalarVariable name="rail[2].wear_depth[123]" valueReference="4523" description="Wear depth at y_123 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 769 -->
    <ScalarVariable name="rail[2].wear_y[124]" valueReference="4224" description="Lateral position y_124 across the rail head (rail profile frame) of wear_depth[124] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0215"/>
    </ScalarVariable>
    <!-- index 770 -->
    <ScalarVariable name="rail[2].wear_depth[124]" valueReference="4524" description="Wear depth at y_124 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 771 -->
    <ScalarVariable name="rail[2].wear_y[125]" valueReference="4225" description="Lateral position y_125 across the rail head (rail profile frame) of wear_depth[125] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.022"/>
    </ScalarVariable>
    <!-- index 772 -->
    <ScalarVariable name="rail[2].wear_depth[125]" valueReference="4525" description="Wear depth at y_125 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 773 -->
    <ScalarVariable name="rail[2].wear_y[126]" valueReference="4226" description="Lateral position y_126 across the rail head (rail profile frame) of wear_depth[126] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0225"/>
    </ScalarVariable>
    <!-- index 774 -->
    <ScalarVariable name="rail[2].wear_depth[126]" valueReference="4526" description="Wear depth at y_126 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 775 -->
    <ScalarVariable name="rail[2].wear_y[127]" valueReference="4227" description="Lateral position y_127 across the rail head (rail profile frame) of wear_depth[127] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.023"/>
    </ScalarVariable>
    <!-- index 776 -->
    <ScalarVariable name="rail[2].wear_depth[127]" valueReference="4527" description="Wear depth at y_127 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 777 -->
    <ScalarVariable name="rail[2].wear_y[128]" valueReference="4228" description="Lateral position y_128 across the rail head (rail profile frame) of wear_depth[128] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0235"/>
    </ScalarVariable>
    <!-- index 778 -->
    <ScalarVariable name="rail[2].wear_depth[128]" valueReference="4528" description="Wear depth at y_128 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 779 -->
    <ScalarVariable name="rail[2].wear_y[129]" valueReference="4229" description="Lateral position y_129 across the rail head (rail profile frame) of wear_depth[129] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.024"/>
    </ScalarVariable>
    <!-- index 780 -->
    <ScalarVariable name="rail[2].wear_depth[129]" valueReference="4529" description="Wear depth at y_129 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 781 -->
    <ScalarVariable name="rail[2].wear_y[130]" valueReference="4230" description="Lateral position y_130 across the rail head (rail profile frame) of wear_depth[130] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0245"/>
    </ScalarVariable>
    <!-- index 782 -->
    <ScalarVariable name="rail[2].wear_depth[130]" valueReference="4530" description="Wear depth at y_130 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 783 -->
    <ScalarVariable name="rail[2].wear_y[131]" valueReference="4231" description="Lateral position y_131 across the rail head (rail profile frame) of wear_depth[131] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.025"/>
    </ScalarVariable>
    <!-- index 784 -->
    <ScalarVariable name="rail[2].wear_depth[131]" valueReference="4531" description="Wear depth at y_131 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 785 -->
    <ScalarVariable name="rail[2].wear_y[132]" valueReference="4232" description="Lateral position y_132 across the rail head (rail profile frame) of wear_depth[132] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.025500000000000002"/>
    </ScalarVariable>
    <!-- index 786 -->
    <ScalarVariable name="rail[2].wear_depth[132]" valueReference="4532" description="Wear depth at y_132 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 787 -->
    <ScalarVariable name="rail[2].wear_y[133]" valueReference="4233" description="Lateral position y_133 across the rail head (rail profile frame) of wear_depth[133] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.026000000000000002"/>
    </ScalarVariable>
    <!-- index 788 -->
    <ScalarVariable name="rail[2].wear_depth[133]" valueReference="4533" description="Wear depth at y_133 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 789 -->
    <ScalarVariable name="rail[2].wear_y[134]" valueReference="4234" description="Lateral position y_134 across the rail head (rail profile frame) of wear_depth[134] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.026500000000000003"/>
    </ScalarVariable>
    <!-- index 790 -->
    <ScalarVariable name="rail[2].wear_depth[134]" valueReference="4534" description="Wear depth at y_134 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 791 -->
    <ScalarVariable name="rail[2].wear_y[135]" valueReference="4235" description="Lateral position y_135 across the rail head (rail profile frame) of wear_depth[135] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.027000000000000003"/>
    </ScalarVariable>
    <!-- index 792 -->
    <ScalarVariable name="rail[2].wear_depth[135]" valueReference="4535" description="Wear depth at y_135 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 793 -->
    <ScalarVariable name="rail[2].wear_y[136]" valueReference="4236" description="Lateral position y_136 across the rail head (rail profile frame) of wear_depth[136] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.027500000000000004"/>
    </ScalarVariable>
    <!-- index 794 -->
    <ScalarVariable name="rail[2].wear_depth[136]" valueReference="4536" description="Wear depth at y_136 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 795 -->
    <ScalarVariable name="rail[2].wear_y[137]" valueReference="4237" description="Lateral position y_137 across the rail head (rail profile frame) of wear_depth[137] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.028000000000000004"/>
    </ScalarVariable>
    <!-- index 796 -->
    <ScalarVariable name="rail[2].wear_depth[137]" valueReference="4537" description="Wear depth at y_137 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 797 -->
    <ScalarVariable name="rail[2].wear_y[138]" valueReference="4238" description="Lateral position y_138 across the rail head (rail profile frame) of wear_depth[138] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.028500000000000004"/>
    </ScalarVariable>
    <!-- index 798 -->
    <ScalarVariable name="rail[2].wear_depth[138]" valueReference="4538" description="Wear depth at y_138 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 799 -->
    <ScalarVariable name="rail[2].wear_y[139]" valueReference="4239" description="Lateral position y_139 across the rail head (rail profile frame) of wear_depth[139] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.029000000000000005"/>
    </ScalarVariable>
    <!-- index 800 -->
    <ScalarVariable name="rail[2].wear_depth[139]" valueReference="4539" description="Wear depth at y_139 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 801 -->
    <ScalarVariable name="rail[2].wear_y[140]" valueReference="4240" description="Lateral position y_140 across the rail head (rail profile frame) of wear_depth[140] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.029500000000000005"/>
    </ScalarVariable>
    <!-- index 802 -->
    <ScalarVariable name="rail[2].wear_depth[140]" valueReference="4540" description="Wear depth at y_140 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 803 -->
    <ScalarVariable name="rail[2].wear_y[141]" valueReference="4241" description="Lateral position y_141 across the rail head (rail profile frame) of wear_depth[141] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.030000000000000006"/>
    </ScalarVariable>
    <!-- index 804 -->
    <ScalarVariable name="rail[2].wear_depth[141]" valueReference="4541" description="Wear depth at y_141 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 805 -->
    <ScalarVariable name="rail[2].wear_y[142]" valueReference="4242" description="Lateral position y_142 across the rail head (rail profile frame) of wear_depth[142] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.030500000000000006"/>
    </ScalarVariable>
    <!-- index 806 -->
    <ScalarVariable name="rail[2].wear_depth[142]" valueReference="4542" description="Wear depth at y_142 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 807 -->
    <ScalarVariable name="rail[2].wear_y[143]" valueReference="4243" description="Lateral position y_143 across the rail head (rail profile frame) of wear_depth[143] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.031000000000000007"/>
    </ScalarVariable>
    <!-- index 808 -->
    <ScalarVariable name="rail[2].wear_depth[143]" valueReference="4543" description="Wear depth at y_143 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 809 -->
    <ScalarVariable name="rail[2].wear_y[144]" valueReference="4244" description="Lateral position y_144 across the rail head (rail profile frame) of wear_depth[144] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03150000000000001"/>
    </ScalarVariable>
    <!-- index 810 -->
    <ScalarVariable name="rail[2].wear_depth[144]" valueReference="4544" description="Wear depth at y_144 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 811 -->
    <ScalarVariable name="rail[2].wear_y[145]" valueReference="4245" description="Lateral position y_145 across the rail head (rail profile frame) of wear_depth[145] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03200000000000001"/>
    </ScalarVariable>
    <!-- index 812 -->
    <ScalarVariable name="rail[2].wear_depth[145]" valueReference="4545" description="Wear depth at y_145 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 813 -->
    <ScalarVariable name="rail[2].wear_y[146]" valueReference="4246" description="Lateral position y_146 across the rail head (rail profile frame) of wear_depth[146] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.032499999999999994"/>
    </ScalarVariable>
    <!-- index 814 -->
    <ScalarVariable name="rail[2].wear_depth[146]" valueReference="4546" description="Wear depth at y_146 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 815 -->
    <ScalarVariable name="rail[2].wear_y[147]" valueReference="4247" description="Lateral position y_147 across the rail head (rail profile frame) of wear_depth[147] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.032999999999999995"/>
    </ScalarVariable>
    <!-- index 816 -->
    <ScalarVariable name="rail[2].wear_depth[147]" valueReference="4547" description="Wear depth at y_147 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 817 -->
    <ScalarVariable name="rail[2].wear_y[148]" valueReference="4248" description="Lateral position y_148 across the rail head (rail profile frame) of wear_depth[148] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.033499999999999995"/>
    </ScalarVariable>
    <!-- index 818 -->
    <ScalarVariable name="rail[2].wear_depth[148]" valueReference="4548" description="Wear depth at y_148 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 819 -->
    <ScalarVariable name="rail[2].wear_y[149]" valueReference="4249" description="Lateral position y_149 across the rail head (rail profile frame) of wear_depth[149] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.033999999999999996"/>
    </ScalarVariable>
    <!-- index 820 -->
    <ScalarVariable name="rail[2].wear_depth[149]" valueReference="4549" description="Wear depth at y_149 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 821 -->
    <ScalarVariable name="rail[2].wear_y[150]" valueReference="4250" description="Lateral position y_150 across the rail head (rail profile frame) of wear_depth[150] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.034499999999999996"/>
    </ScalarVariable>
    <!-- index 822 -->
    <ScalarVariable name="rail[2].wear_depth[150]" valueReference="4550" description="Wear depth at y_150 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 823 -->
    <ScalarVariable name="rail[2].wear_y[151]" valueReference="4251" description="Lateral position y_151 across the rail head (rail profile frame) of wear_depth[151] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.034999999999999996"/>
    </ScalarVariable>
    <!-- index 824 -->
    <ScalarVariable name="rail[2].wear_depth[151]" valueReference="4551" description="Wear depth at y_151 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 825 -->
    <ScalarVariable name="rail[2].wear_y[152]" valueReference="4252" description="Lateral position y_152 across the rail head (rail profile frame) of wear_depth[152] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0355"/>
    </ScalarVariable>
    <!-- index 826 -->
    <ScalarVariable name="rail[2].wear_depth[152]" valueReference="4552" description="Wear depth at y_152 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 827 -->
    <ScalarVariable name="rail[2].wear_y[153]" valueReference="4253" description="Lateral position y_153 across the rail head (rail profile frame) of wear_depth[153] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.036"/>
    </ScalarVariable>
    <!-- index 828 -->
    <ScalarVariable name="rail[2].wear_depth[153]" valueReference="4553" description="Wear depth at y_153 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 829 -->
    <ScalarVariable name="rail[2].wear_y[154]" valueReference="4254" description="Lateral position y_154 across the rail head (rail profile frame) of wear_depth[154] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0365"/>
    </ScalarVariable>
    <!-- index 830 -->
    <ScalarVariable name="rail[2].wear_depth[154]" valueReference="4554" description="Wear depth at y_154 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 831 -->
    <ScalarVariable name="rail[2].wear_y[155]" valueReference="4255" description="Lateral position y_155 across the rail head (rail profile frame) of wear_depth[155] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.037"/>
    </ScalarVariable>
    <!-- index 832 -->
    <ScalarVariable name="rail[2].wear_depth[155]" valueReference="4555" description="Wear depth at y_155 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 833 -->
    <ScalarVariable name="rail[2].wear_y[156]" valueReference="4256" description="Lateral position y_156 across the rail head (rail profile frame) of wear_depth[156] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0375"/>
    </ScalarVariable>
    <!-- index 834 -->
    <ScalarVariable name="rail[2].wear_depth[156]" valueReference="4556" description="Wear depth at y_156 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 835 -->
    <ScalarVariable name="rail[2].wear_y[157]" valueReference="4257" description="Lateral position y_157 across the rail head (rail profile frame) of wear_depth[157] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.038"/>
    </ScalarVariable>
    <!-- index 836 -->
    <ScalarVariable name="rail[2].wear_depth[157]" valueReference="4557" description="Wear depth at y_157 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 837 -->
    <ScalarVariable name="rail[2].wear_y[158]" valueReference="4258" description="Lateral position y_158 across the rail head (rail profile frame) of wear_depth[158] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0385"/>
    </ScalarVariable>
    <!-- index 838 -->
    <ScalarVariable name="rail[2].wear_depth[158]" valueReference="4558" description="Wear depth at y_158 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 839 -->
    <ScalarVariable name="rail[2].wear_y[159]" valueReference="4259" description="Lateral position y_159 across the rail head (rail profile frame) of wear_depth[159] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.039"/>
    </ScalarVariable>
    <!-- index 840 -->
    <ScalarVariable name="rail[2].wear_depth[159]" valueReference="4559" description="Wear depth at y_159 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 841 -->
    <ScalarVariable name="rail[2].wear_y[160]" valueReference="4260" description="Lateral position y_160 across the rail head (rail profile frame) of wear_depth[160] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0395"/>
    </ScalarVariable>
    <!-- index 842 -->
    <ScalarVariable name="rail[2].wear_depth[160]" valueReference="4560" description="Wear depth at y_160 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 843 -->
    <ScalarVariable name="rail[2].wear_y[161]" valueReference="4261" description="Lateral position y_161 across the rail head (rail profile frame) of wear_depth[161] (rail 2, right, low)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04"/>
    </ScalarVariable>
    <!-- index 844 -->
    <ScalarVariable name="rail[2].wear_depth[161]" valueReference="4561" description="Wear depth at y_161 across the head at the analysis section, cumulative with the current pass so far (rail 2, right, low)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 845 -->
    <ScalarVariable name="track.irregularity_spectrum" valueReference="10" description="Track irregularity spectrum generated along the route (not in the paper): none (default), fra1 .. fra6 (US FRA track classes, 6 the best), german_low, german_high (vertical profile, alignment and cross-level)" causality="parameter" variability="fixed">
      <String start="none"/>
    </ScalarVariable>
    <!-- index 846 -->
    <ScalarVariable name="track.irregularity_file" valueReference="11" description="CSV file of the rails&apos; irregularities (resource name or path): s, left lateral, left vertical, right lateral, right vertical in m (lateral +right, vertical +down; left = the high rail), linear in s, added to a generated spectrum; empty (default): none" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <!-- index 847 -->
    <ScalarVariable name="track.irregularity_seed" valueReference="10" description="Seed of the random phases of the generated irregularity: the same seed, spectrum, band and route give the same track" causality="parameter" variability="fixed">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- index 848 -->
    <ScalarVariable name="track.irregularity_wavelength_min" valueReference="40" description="Shortest wavelength of the generated irregularity (default 1 m)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.1" max="100" start="1"/>
    </ScalarVariable>
    <!-- index 849 -->
    <ScalarVariable name="track.irregularity_wavelength_max" valueReference="41" description="Longest wavelength of the generated irregularity (default 120 m); above the shortest" causality="parameter" variability="fixed">
      <Real unit="m" min="1" max="1000" start="120"/>
    </ScalarVariable>
    <!-- index 850 -->
    <ScalarVariable name="track.irregularity_scale" valueReference="42" description="Factor on the generated irregularity&apos;s amplitudes (default 1: the spectrum as published)" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="100" start="1"/>
    </ScalarVariable>
    <!-- index 851 -->
    <ScalarVariable name="track.newmark" valueReference="5" description="true: the flexible track integrated by Newmark&apos;s average acceleration (implicit; the vehicle by Zhai&apos;s explicit method, the wheel-rail forces at each step&apos;s end with the track&apos;s predictors), so that its top rail mode no longer sets the internal step; false (default): the track by Zhai&apos;s explicit method with the vehicle" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="32" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="397" dependencies=""/>
      <Unknown index="398" dependencies=""/>
      <Unknown index="399" dependencies=""/>
      <Unknown index="400" dependencies=""/>
      <Unknown index="401" dependencies=""/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies=""/>
      <Unknown index="404" dependencies=""/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies=""/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies=""/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
      <Unknown index="424" dependencies=""/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies=""/>
      <Unknown index="429" dependencies=""/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies=""/>
      <Unknown index="432" dependencies=""/>
      <Unknown index="433" dependencies=""/>
      <Unknown index="434" dependencies=""/>
      <Unknown index="435" dependencies=""/>
      <Unknown index="436" dependencies=""/>
      <Unknown index="437" dependencies=""/>
      <Unknown index="438" dependencies=""/>
      <Unknown index="439" dependencies=""/>
      <Unknown index="440" dependencies=""/>
      <Unknown index="441" dependencies=""/>
      <Unknown index="442" dependencies=""/>
      <Unknown index="443" dependencies=""/>
      <Unknown index="444" dependencies=""/>
      <Unknown index="445" dependencies=""/>
      <Unknown index="446" dependencies=""/>
      <Unknown index="447" dependencies=""/>
      <Unknown index="448" dependencies=""/>
      <Unknown index="449" dependencies=""/>
      <Unknown index="450" dependencies=""/>
      <Unknown index="451" dependencies=""/>
      <Unknown index="452" dependencies=""/>
      <Unknown index="453" dependencies=""/>
      <Unknown index="454" dependencies=""/>
      <Unknown index="455" dependencies=""/>
      <Unknown index="456" dependencies=""/>
      <Unknown index="457" dependencies=""/>
      <Unknown index="458" dependencies=""/>
      <Unknown index="459" dependencies=""/>
      <Unknown index="460" dependencies=""/>
      <Unknown index="461" dependencies=""/>
      <Unknown index="462" dependencies=""/>
      <Unknown index="463" dependencies=""/>
      <Unknown index="464" dependencies=""/>
      <Unknown index="465" dependencies=""/>
      <Unknown index="466" dependencies=""/>
      <Unknown index="467" dependencies=""/>
      <Unknown index="468" dependencies=""/>
      <Unknown index="469" dependencies=""/>
      <Unknown index="470" dependencies=""/>
      <Unknown index="471" dependencies=""/>
      <Unknown index="472" dependencies=""/>
      <Unknown index="473" dependencies=""/>
      <Unknown index="474" dependencies=""/>
      <Unknown index="475" dependencies=""/>
      <Unknown index="476" dependencies=""/>
      <Unknown index="477" dependencies=""/>
      <Unknown index="478" dependencies=""/>
      <Unknown index="479" dependencies=""/>
      <Unknown index="480" dependencies=""/>
      <Unknown index="481" dependencies=""/>
      <Unknown index="482" dependencies=""/>
      <Unknown index="483" dependencies=""/>
      <Unknown index="484" dependencies=""/>
      <Unknown index="485" dependencies=""/>
      <Unknown index="486" dependencies=""/>
      <Unknown index="487" dependencies=""/>
      <Unknown index="488" dependencies=""/>
      <Unknown index="489" dependencies=""/>
      <Unknown index="490" dependencies=""/>
      <Unknown index="491" dependencies=""/>
      <Unknown index="492" dependencies=""/>
      <Unknown index="493" dependencies=""/>
      <Unknown index="494" dependencies=""/>
      <Unknown index="495" dependencies=""/>
      <Unknown index="496" dependencies=""/>
      <Unknown index="497" dependencies=""/>
      <Unknown index="498" dependencies=""/>
      <Unknown index="499" dependencies=""/>
      <Unknown index="500" dependencies=""/>
      <Unknown index="501" dependencies=""/>
      <Unknown index="502" dependencies=""/>
      <Unknown index="503" dependencies=""/>
      <Unknown index="504" dependencies=""/>
      <Unknown index="505" dependencies=""/>
      <Unknown index="506" dependencies=""/>
      <Unknown index="507" dependencies=""/>
      <Unknown index="508" dependencies=""/>
      <Unknown index="509" dependencies=""/>
      <Unknown index="510" dependencies=""/>
      <Unknown index="511" dependencies=""/>
      <Unknown index="512" dependencies=""/>
      <Unknown index="513" dependencies=""/>
      <Unknown index="514" dependencies=""/>
      <Unknown index="515" dependencies=""/>
      <Unknown index="516" dependencies=""/>
      <Unknown index="517" dependencies=""/>
      <Unknown index="518" dependencies=""/>
      <Unknown index="519" dependencies=""/>
      <Unknown index="520" dependencies=""/>
      <Unknown index="521" dependencies=""/>
      <Unknown index="522" dependencies=""/>
      <Unknown index="523" dependencies=""/>
      <Unknown index="524" dependencies=""/>
      <Unknown index="525" dependencies=""/>
      <Unknown index="526" dependencies=""/>
      <Unknown index="527" dependencies=""/>
      <Unknown index="528" dependencies=""/>
      <Unknown index="529" dependencies=""/>
      <Unknown index="530" dependencies=""/>
      <Unknown index="531" dependencies=""/>
      <Unknown index="532" dependencies=""/>
      <Unknown index="533" dependencies=""/>
      <Unknown index="534" dependencies=""/>
      <Unknown index="535" dependencies=""/>
      <Unknown index="536" dependencies=""/>
      <Unknown index="537" dependencies=""/>
      <Unknown index="538" dependencies=""/>
      <Unknown index="539" dependencies=""/>
      <Unknown index="540" dependencies=""/>
      <Unknown index="541" dependencies=""/>
      <Unknown index="542" dependencies=""/>
      <Unknown index="543" dependencies=""/>
      <Unknown index="544" dependencies=""/>
      <Unknown index="545" dependencies=""/>
      <Unknown index="546" dependencies=""/>
      <Unknown index="547" dependencies=""/>
      <Unknown index="548" dependencies=""/>
      <Unknown index="549" dependencies=""/>
      <Unknown index="550" dependencies=""/>
      <Unknown index="551" dependencies=""/>
      <Unknown index="552" dependencies=""/>
      <Unknown index="553" dependencies=""/>
      <Unknown index="554" dependencies=""/>
      <Unknown index="555" dependencies=""/>
      <Unknown index="556" dependencies=""/>
      <Unknown index="557" dependencies=""/>
      <Unknown index="558" dependencies=""/>
      <Unknown index="559" dependencies=""/>
      <Unknown index="560" dependencies=""/>
      <Unknown index="561" dependencies=""/>
      <Unknown index="562" dependencies=""/>
      <Unknown index="563" dependencies=""/>
      <Unknown index="564" dependencies=""/>
      <Unknown index="565" dependencies=""/>
      <Unknown index="566" dependencies=""/>
      <Unknown index="567" dependencies=""/>
      <Unknown index="568" dependencies=""/>
      <Unknown index="569" dependencies=""/>
      <Unknown index="570" dependencies=""/>
      <Unknown index="571" dependencies=""/>
      <Unknown index="572" dependencies=""/>
      <Unknown index="573" dependencies=""/>
      <Unknown index="574" dependencies=""/>
      <Unknown index="575" dependencies=""/>
      <Unknown index="576" dependencies=""/>
      <Unknown index="577" dependencies=""/>
      <Unknown index="578" dependencies=""/>
      <Unknown index="579" dependencies=""/>
      <Unknown index="580" dependencies=""/>
      <Unknown index="581" dependencies=""/>
      <Unknown index="582" dependencies=""/>
      <Unknown index="583" dependencies=""/>
      <Unknown index="584" dependencies=""/>
      <Unknown index="585" dependencies=""/>
      <Unknown index="586" dependencies=""/>
      <Unknown index="587" dependencies=""/>
      <Unknown index="588" dependencies=""/>
      <Unknown index="589" dependencies=""/>
      <Unknown index="590" dependencies=""/>
      <Unknown index="591" dependencies=""/>
      <Unknown index="592" dependencies=""/>
      <Unknown index="593" dependencies=""/>
      <Unknown index="594" dependencies=""/>
      <Unknown index="595" dependencies=""/>
      <Unknown index="596" dependencies=""/>
      <Unknown index="597" dependencies=""/>
      <Unknown index="598" dependencies=""/>
      <Unknown index="599" dependencies=""/>
      <Unknown index="600" dependencies=""/>
      <Unknown index="601" dependencies=""/>
      <Unknown index="602" dependencies=""/>
      <Unknown index="603" dependencies=""/>
      <Unknown index="604" dependencies=""/>
      <Unknown index="605" dependencies=""/>
      <Unknown index="606" dependencies=""/>
      <Unknown index="607" dependencies=""/>
      <Unknown index="608" dependencies=""/>
      <Unknown index="609" dependencies=""/>
      <Unknown index="610" dependencies=""/>
      <Unknown index="611" dependencies=""/>
      <Unknown index="612" dependencies=""/>
      <Unknown index="613" dependencies=""/>
      <Unknown index="614" dependencies=""/>
      <Unknown index="615" dependencies=""/>
      <Unknown index="616" dependencies=""/>
      <Unknown index="617" dependencies=""/>
      <Unknown index="618" dependencies=""/>
      <Unknown index="619" dependencies=""/>
      <Unknown index="620" dependencies=""/>
      <Unknown index="621" dependencies=""/>
      <Unknown index="622" dependencies=""/>
      <Unknown index="623" dependencies=""/>
      <Unknown index="624" dependencies=""/>
      <Unknown index="625" dependencies=""/>
      <Unknown index="626" dependencies=""/>
      <Unknown index="627" dependencies=""/>
      <Unknown index="628" dependencies=""/>
      <Unknown index="629" dependencies=""/>
      <Unknown index="630" dependencies=""/>
      <Unknown index="631" dependencies=""/>
      <Unknown index="632" dependencies=""/>
      <Unknown index="633" dependencies=""/>
      <Unknown index="634" dependencies=""/>
      <Unknown index="635" dependencies=""/>
      <Unknown index="636" dependencies=""/>
      <Unknown index="637" dependencies=""/>
      <Unknown index="638" dependencies=""/>
      <Unknown index="639" dependencies=""/>
      <Unknown index="640" dependencies=""/>
      <Unknown index="641" dependencies=""/>
      <Unknown index="642" dependencies=""/>
      <Unknown index="643" dependencies=""/>
      <Unknown index="644" dependencies=""/>
      <Unknown index="645" dependencies=""/>
      <Unknown index="646" dependencies=""/>
      <Unknown index="647" dependencies=""/>
      <Unknown index="648" dependencies=""/>
      <Unknown index="649" dependencies=""/>
      <Unknown index="650" dependencies=""/>
      <Unknown index="651" dependencies=""/>
      <Unknown index="652" dependencies=""/>
      <Unknown index="653" dependencies=""/>
      <Unknown index="654" dependencies=""/>
      <Unknown index="655" dependencies=""/>
      <Unknown index="656" dependencies=""/>
      <Unknown index="657" dependencies=""/>
      <Unknown index="658" dependencies=""/>
      <Unknown index="659" dependencies=""/>
      <Unknown index="660" dependencies=""/>
      <Unknown index="661" dependencies=""/>
      <Unknown index="662" dependencies=""/>
      <Unknown index="663" dependencies=""/>
      <Unknown index="664" dependencies=""/>
      <Unknown index="665" dependencies=""/>
      <Unknown index="666" dependencies=""/>
      <Unknown index="667" dependencies=""/>
      <Unknown index="668" dependencies=""/>
      <Unknown index="669" dependencies=""/>
      <Unknown index="670" dependencies=""/>
      <Unknown index="671" dependencies=""/>
      <Unknown index="672" dependencies=""/>
      <Unknown index="673" dependencies=""/>
      <Unknown index="674" dependencies=""/>
      <Unknown index="675" dependencies=""/>
      <Unknown index="676" dependencies=""/>
      <Unknown index="677" dependencies=""/>
      <Unknown index="678" dependencies=""/>
      <Unknown index="679" dependencies=""/>
      <Unknown index="680" dependencies=""/>
      <Unknown index="681" dependencies=""/>
      <Unknown index="682" dependencies=""/>
      <Unknown index="683" dependencies=""/>
      <Unknown index="684" dependencies=""/>
      <Unknown index="685" dependencies=""/>
      <Unknown index="686" dependencies=""/>
      <Unknown index="687" dependencies=""/>
      <Unknown index="688" dependencies=""/>
      <Unknown index="689" dependencies=""/>
      <Unknown index="690" dependencies=""/>
      <Unknown index="691" dependencies=""/>
      <Unknown index="692" dependencies=""/>
      <Unknown index="693" dependencies=""/>
      <Unknown index="694" dependencies=""/>
      <Unknown index="695" dependencies=""/>
      <Unknown index="696" dependencies=""/>
      <Unknown index="697" dependencies=""/>
      <Unknown index="698" dependencies=""/>
      <Unknown index="699" dependencies=""/>
      <Unknown index="700" dependencies=""/>
      <Unknown index="701" dependencies=""/>
      <Unknown index="702" dependencies=""/>
      <Unknown index="703" dependencies=""/>
      <Unknown index="704" dependencies=""/>
      <Unknown index="705" dependencies=""/>
      <Unknown index="706" dependencies=""/>
      <Unknown index="707" dependencies=""/>
      <Unknown index="708" dependencies=""/>
      <Unknown index="709" dependencies=""/>
      <Unknown index="710" dependencies=""/>
      <Unknown index="711" dependencies=""/>
      <Unknown index="712" dependencies=""/>
      <Unknown index="713" dependencies=""/>
      <Unknown index="714" dependencies=""/>
      <Unknown index="715" dependencies=""/>
      <Unknown index="716" dependencies=""/>
      <Unknown index="717" dependencies=""/>
      <Unknown index="718" dependencies=""/>
      <Unknown index="719" dependencies=""/>
      <Unknown index="720" dependencies=""/>
      <Unknown index="721" dependencies=""/>
      <Unknown index="722" dependencies=""/>
      <Unknown index="723" dependencies=""/>
      <Unknown index="724" dependencies=""/>
      <Unknown index="725" dependencies=""/>
      <Unknown index="726" dependencies=""/>
      <Unknown index="727" dependencies=""/>
      <Unknown index="728" dependencies=""/>
      <Unknown index="729" dependencies=""/>
      <Unknown index="730" dependencies=""/>
      <Unknown index="731" dependencies=""/>
      <Unknown index="732" dependencies=""/>
      <Unknown index="733" dependencies=""/>
      <Unknown index="734" dependencies=""/>
      <Unknown index="735" dependencies=""/>
      <Unknown index="736" dependencies=""/>
      <Unknown index="737" dependencies=""/>
      <Unknown index="738" dependencies=""/>
      <Unknown index="739" dependencies=""/>
      <Unknown index="740" dependencies=""/>
      <Unknown index="741" dependencies=""/>
      <Unknown index="742" dependencies=""/>
      <Unknown index="743" dependencies=""/>
      <Unknown index="744" dependencies=""/>
      <Unknown index="745" dependencies=""/>
      <Unknown index="746" dependencies=""/>
      <Unknown index="747" dependencies=""/>
      <Unknown index="748" dependencies=""/>
      <Unknown index="749" dependencies=""/>
      <Unknown index="750" dependencies=""/>
      <Unknown index="751" dependencies=""/>
      <Unknown index="752" dependencies=""/>
      <Unknown index="753" dependencies=""/>
      <Unknown index="754" dependencies=""/>
      <Unknown index="755" dependencies=""/>
      <Unknown index="756" dependencies=""/>
      <Unknown index="757" dependencies=""/>
      <Unknown index="758" dependencies=""/>
      <Unknown index="759" dependencies=""/>
      <Unknown index="760" dependencies=""/>
      <Unknown index="761" dependencies=""/>
      <Unknown index="762" dependencies=""/>
      <Unknown index="763" dependencies=""/>
      <Unknown index="764" dependencies=""/>
      <Unknown index="765" dependencies=""/>
      <Unknown index="766" dependencies=""/>
      <Unknown index="767" dependencies=""/>
      <Unknown index="768" dependencies=""/>
      <Unknown index="769" dependencies=""/>
      <Unknown index="770" dependencies=""/>
      <Unknown index="771" dependencies=""/>
      <Unknown index="772" dependencies=""/>
      <Unknown index="773" dependencies=""/>
      <Unknown index="774" dependencies=""/>
      <Unknown index="775" dependencies=""/>
      <Unknown index="776" dependencies=""/>
      <Unknown index="777" dependencies=""/>
      <Unknown index="778" dependencies=""/>
      <Unknown index="779" dependencies=""/>
      <Unknown index="780" dependencies=""/>
      <Unknown index="781" dependencies=""/>
      <Unknown index="782" dependencies=""/>
      <Unknown index="783" dependencies=""/>
      <Unknown index="784" dependencies=""/>
      <Unknown index="785" dependencies=""/>
      <Unknown index="786" dependencies=""/>
      <Unknown index="787" dependencies=""/>
      <Unknown index="788" dependencies=""/>
      <Unknown index="789" dependencies=""/>
      <Unknown index="790" dependencies=""/>
      <Unknown index="791" dependencies=""/>
      <Unknown index="792" dependencies=""/>
      <Unknown index="793" dependencies=""/>
      <Unknown index="794" dependencies=""/>
      <Unknown index="795" dependencies=""/>
      <Unknown index="796" dependencies=""/>
      <Unknown index="797" dependencies=""/>
      <Unknown index="798" dependencies=""/>
      <Unknown index="799" dependencies=""/>
      <Unknown index="800" dependencies=""/>
      <Unknown index="801" dependencies=""/>
      <Unknown index="802" dependencies=""/>
      <Unknown index="803" dependencies=""/>
      <Unknown index="804" dependencies=""/>
      <Unknown index="805" dependencies=""/>
      <Unknown index="806" dependencies=""/>
      <Unknown index="807" dependencies=""/>
      <Unknown index="808" dependencies=""/>
      <Unknown index="809" dependencies=""/>
      <Unknown index="810" dependencies=""/>
      <Unknown index="811" dependencies=""/>
      <Unknown index="812" dependencies=""/>
      <Unknown index="813" dependencies=""/>
      <Unknown index="814" dependencies=""/>
      <Unknown index="815" dependencies=""/>
      <Unknown index="816" dependencies=""/>
      <Unknown index="817" dependencies=""/>
      <Unknown index="818" dependencies=""/>
      <Unknown index="819" dependencies=""/>
      <Unknown index="820" dependencies=""/>
      <Unknown index="821" dependencies=""/>
      <Unknown index="822" dependencies=""/>
      <Unknown index="823" dependencies=""/>
      <Unknown index="824" dependencies=""/>
      <Unknown index="825" dependencies=""/>
      <Unknown index="826" dependencies=""/>
      <Unknown index="827" dependencies=""/>
      <Unknown index="828" dependencies=""/>
      <Unknown index="829" dependencies=""/>
      <Unknown index="830" dependencies=""/>
      <Unknown index="831" dependencies=""/>
      <Unknown index="832" dependencies=""/>
      <Unknown index="833" dependencies=""/>
      <Unknown index="834" dependencies=""/>
      <Unknown index="835" dependencies=""/>
      <Unknown index="836" dependencies=""/>
      <Unknown index="837" dependencies=""/>
      <Unknown index="838" dependencies=""/>
      <Unknown index="839" dependencies=""/>
      <Unknown index="840" dependencies=""/>
      <Unknown index="841" dependencies=""/>
      <Unknown index="842" dependencies=""/>
      <Unknown index="843" dependencies=""/>
      <Unknown index="844" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="32"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="199"/>
      <Unknown index="201"/>
      <Unknown index="203"/>
      <Unknown index="205"/>
      <Unknown index="207"/>
      <Unknown index="209"/>
      <Unknown index="211"/>
      <Unknown index="213"/>
      <Unknown index="215"/>
      <Unknown index="217"/>
      <Unknown index="219"/>
      <Unknown index="221"/>
      <Unknown index="223"/>
      <Unknown index="225"/>
      <Unknown index="227"/>
      <Unknown index="229"/>
      <Unknown index="231"/>
      <Unknown index="233"/>
      <Unknown index="235"/>
      <Unknown index="237"/>
      <Unknown index="239"/>
      <Unknown index="241"/>
      <Unknown index="243"/>
      <Unknown index="245"/>
      <Unknown index="247"/>
      <Unknown index="249"/>
      <Unknown index="251"/>
      <Unknown index="253"/>
      <Unknown index="255"/>
      <Unknown index="257"/>
      <Unknown index="259"/>
      <Unknown index="261"/>
      <Unknown index="263"/>
      <Unknown index="265"/>
      <Unknown index="267"/>
      <Unknown index="269"/>
      <Unknown index="271"/>
      <Unknown index="273"/>
      <Unknown index="275"/>
      <Unknown index="277"/>
      <Unknown index="279"/>
      <Unknown index="281"/>
      <Unknown index="283"/>
      <Unknown index="285"/>
      <Unknown index="287"/>
      <Unknown index="289"/>
      <Unknown index="291"/>
      <Unknown index="293"/>
      <Unknown index="295"/>
      <Unknown index="297"/>
      <Unknown index="299"/>
      <Unknown index="301"/>
      <Unknown index="303"/>
      <Unknown index="305"/>
      <Unknown index="307"/>
      <Unknown index="309"/>
      <Unknown index="311"/>
      <Unknown index="313"/>
      <Unknown index="315"/>
      <Unknown index="317"/>
      <Unknown index="319"/>
      <Unknown index="321"/>
      <Unknown index="323"/>
      <Unknown index="325"/>
      <Unknown index="327"/>
      <Unknown index="329"/>
      <Unknown index="331"/>
      <Unknown index="333"/>
      <Unknown index="335"/>
      <Unknown index="337"/>
      <Unknown index="339"/>
      <Unknown index="341"/>
      <Unknown index="343"/>
      <Unknown index="345"/>
      <Unknown index="347"/>
      <Unknown index="349"/>
      <Unknown index="351"/>
      <Unknown index="353"/>
      <Unknown index="355"/>
      <Unknown index="357"/>
      <Unknown index="359"/>
      <Unknown index="361"/>
      <Unknown index="363"/>
      <Unknown index="365"/>
      <Unknown index="367"/>
      <Unknown index="369"/>
      <Unknown index="371"/>
      <Unknown index="373"/>
      <Unknown index="375"/>
      <Unknown index="377"/>
      <Unknown index="379"/>
      <Unknown index="381"/>
      <Unknown index="383"/>
      <Unknown index="385"/>
      <Unknown index="387"/>
      <Unknown index="389"/>
      <Unknown index="391"/>
      <Unknown index="393"/>
      <Unknown index="395"/>
      <Unknown index="397"/>
      <Unknown index="399"/>
      <Unknown index="401"/>
      <Unknown index="403"/>
      <Unknown index="405"/>
      <Unknown index="407"/>
      <Unknown index="409"/>
      <Unknown index="411"/>
      <Unknown index="413"/>
      <Unknown index="415"/>
      <Unknown index="417"/>
      <Unknown index="419"/>
      <Unknown index="421"/>
      <Unknown index="423"/>
      <Unknown index="425"/>
      <Unknown index="427"/>
      <Unknown index="429"/>
      <Unknown index="431"/>
      <Unknown index="433"/>
      <Unknown index="435"/>
      <Unknown index="437"/>
      <Unknown index="439"/>
      <Unknown index="441"/>
      <Unknown index="443"/>
      <Unknown index="445"/>
      <Unknown index="447"/>
      <Unknown index="449"/>
      <Unknown index="451"/>
      <Unknown index="453"/>
      <Unknown index="455"/>
      <Unknown index="457"/>
      <Unknown index="459"/>
      <Unknown index="461"/>
      <Unknown index="463"/>
      <Unknown index="465"/>
      <Unknown index="467"/>
      <Unknown index="469"/>
      <Unknown index="471"/>
      <Unknown index="473"/>
      <Unknown index="475"/>
      <Unknown index="477"/>
      <Unknown index="479"/>
      <Unknown index="481"/>
      <Unknown index="483"/>
      <Unknown index="485"/>
      <Unknown index="487"/>
      <Unknown index="489"/>
      <Unknown index="491"/>
      <Unknown index="493"/>
      <Unknown index="495"/>
      <Unknown index="497"/>
      <Unknown index="499"/>
      <Unknown index="501"/>
      <Unknown index="503"/>
      <Unknown index="505"/>
      <Unknown index="507"/>
      <Unknown index="509"/>
      <Unknown index="511"/>
      <Unknown index="513"/>
      <Unknown index="515"/>
      <Unknown index="517"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="524"/>
      <Unknown index="526"/>
      <Unknown index="528"/>
      <Unknown index="530"/>
      <Unknown index="532"/>
      <Unknown index="534"/>
      <Unknown index="536"/>
      <Unknown index="538"/>
      <Unknown index="540"/>
      <Unknown index="542"/>
      <Unknown index="544"/>
      <Unknown index="546"/>
      <Unknown index="548"/>
      <Unknown index="550"/>
      <Unknown index="552"/>
      <Unknown index="554"/>
      <Unknown index="556"/>
      <Unknown index="558"/>
      <Unknown index="560"/>
      <Unknown index="562"/>
      <Unknown index="564"/>
      <Unknown index="566"/>
      <Unknown index="568"/>
      <Unknown index="570"/>
      <Unknown index="572"/>
      <Unknown index="574"/>
      <Unknown index="576"/>
      <Unknown index="578"/>
      <Unknown index="580"/>
      <Unknown index="582"/>
      <Unknown index="584"/>
      <Unknown index="586"/>
      <Unknown index="588"/>
      <Unknown index="590"/>
      <Unknown index="592"/>
      <Unknown index="594"/>
      <Unknown index="596"/>
      <Unknown index="598"/>
      <Unknown index="600"/>
      <Unknown index="602"/>
      <Unknown index="604"/>
      <Unknown index="606"/>
      <Unknown index="608"/>
      <Unknown index="610"/>
      <Unknown index="612"/>
      <Unknown index="614"/>
      <Unknown index="616"/>
      <Unknown index="618"/>
      <Unknown index="620"/>
      <Unknown index="622"/>
      <Unknown index="624"/>
      <Unknown index="626"/>
      <Unknown index="628"/>
      <Unknown index="630"/>
      <Unknown index="632"/>
      <Unknown index="634"/>
      <Unknown index="636"/>
      <Unknown index="638"/>
      <Unknown index="640"/>
      <Unknown index="642"/>
      <Unknown index="644"/>
      <Unknown index="646"/>
      <Unknown index="648"/>
      <Unknown index="650"/>
      <Unknown index="652"/>
      <Unknown index="654"/>
      <Unknown index="656"/>
      <Unknown index="658"/>
      <Unknown index="660"/>
      <Unknown index="662"/>
      <Unknown index="664"/>
      <Unknown index="666"/>
      <Unknown index="668"/>
      <Unknown index="670"/>
      <Unknown index="672"/>
      <Unknown index="674"/>
      <Unknown index="676"/>
      <Unknown index="678"/>
      <Unknown index="680"/>
      <Unknown index="682"/>
      <Unknown index="684"/>
      <Unknown index="686"/>
      <Unknown index="688"/>
      <Unknown index="690"/>
      <Unknown index="692"/>
      <Unknown index="694"/>
      <Unknown index="696"/>
      <Unknown index="698"/>
      <Unknown index="700"/>
      <Unknown index="702"/>
      <Unknown index="704"/>
      <Unknown index="706"/>
      <Unknown index="708"/>
      <Unknown index="710"/>
      <Unknown index="712"/>
      <Unknown index="714"/>
      <Unknown index="716"/>
      <Unknown index="718"/>
      <Unknown index="720"/>
      <Unknown index="722"/>
      <Unknown index="724"/>
      <Unknown index="726"/>
      <Unknown index="728"/>
      <Unknown index="730"/>
      <Unknown index="732"/>
      <Unknown index="734"/>
      <Unknown index="736"/>
      <Unknown index="738"/>
      <Unknown index="740"/>
      <Unknown index="742"/>
      <Unknown index="744"/>
      <Unknown index="746"/>
      <Unknown index="748"/>
      <Unknown index="750"/>
      <Unknown index="752"/>
      <Unknown index="754"/>
      <Unknown index="756"/>
      <Unknown index="758"/>
      <Unknown index="760"/>
      <Unknown index="762"/>
      <Unknown index="764"/>
      <Unknown index="766"/>
      <Unknown index="768"/>
      <Unknown index="770"/>
      <Unknown index="772"/>
      <Unknown index="774"/>
      <Unknown index="776"/>
      <Unknown index="778"/>
      <Unknown index="780"/>
      <Unknown index="782"/>
      <Unknown index="784"/>
      <Unknown index="786"/>
      <Unknown index="788"/>
      <Unknown index="790"/>
      <Unknown index="792"/>
      <Unknown index="794"/>
      <Unknown index="796"/>
      <Unknown index="798"/>
      <Unknown index="800"/>
      <Unknown index="802"/>
      <Unknown index="804"/>
      <Unknown index="806"/>
      <Unknown index="808"/>
      <Unknown index="810"/>
      <Unknown index="812"/>
      <Unknown index="814"/>
      <Unknown index="816"/>
      <Unknown index="818"/>
      <Unknown index="820"/>
      <Unknown index="822"/>
      <Unknown index="824"/>
      <Unknown index="826"/>
      <Unknown index="828"/>
      <Unknown index="830"/>
      <Unknown index="832"/>
      <Unknown index="834"/>
      <Unknown index="836"/>
      <Unknown index="838"/>
      <Unknown index="840"/>
      <Unknown index="842"/>
      <Unknown index="844"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
