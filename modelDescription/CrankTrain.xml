<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CrankTrain" guid="{f77880db-8ec0-0215-453f-a4b2ce222d3c}" description="Crank-slider kinematics and dynamics with cylinder gas pressure, bearing loads and floating main journals" version="0.3.0" generationTool="tribodyn 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="CrankTrain" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
      <DisplayUnit name="um" factor="1000000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000.0"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="g" factor="1000.0"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N/s">
      <BaseUnit kg="1" m="1" s="-3"/>
      <DisplayUnit name="kN/s" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="kN/m" factor="0.001"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="kN.s/m" factor="0.001"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="mJ" factor="1000.0"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1.0" offset="-273.15"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Why a call returned fmi2Error or fmi2Fatal"/>
    <Category name="logStatusWarning" description="Calls that went through with a warning"/>
    <Category name="logCalls" description="Every FMI function call and its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.13333333333333333" stepSize="0.0001"/>
  <ModelVariables>
    <!-- Index 1 -->
    <ScalarVariable name="bore" valueReference="0" description="Cylinder bore" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" start="0.0762"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="crank_radius" valueReference="1" description="Crank radius (half the stroke without offsets)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" start="0.05555"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="conrod_length" valueReference="2" description="Con-rod length, gudgeon pin to crank pin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" start="0.2413"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="pin_offset" valueReference="3" description="Gudgeon-pin offset from the cylinder axis, positive towards the thrust side" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="crank_offset" valueReference="4" description="Crank-axis offset from the cylinder axis, positive towards the thrust side" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="piston_mass" valueReference="5" description="Piston mass (rings included)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="g" min="0.0" start="0.5"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="pin_mass" valueReference="6" description="Gudgeon-pin mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="g" min="0.0" start="0.1"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="conrod_mass" valueReference="7" description="Con-rod mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="g" min="0.0" start="2.0"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="conrod_inertia" valueReference="8" description="Con-rod moment of inertia about its centre of mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="0.012"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="conrod_cg" valueReference="9" description="Distance of the con-rod&apos;s centre of mass from the big end" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" start="0.06"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="crank_inertia" valueReference="10" description="Polar moment of inertia of crank and flywheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="2.47"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="initial_speed" valueReference="11" description="Crank speed at the start (the prescribed speed in speed_mode 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="188.49555921538757"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="initial_crank_angle" valueReference="12" description="Crank angle at the start, 0 at firing TDC (crank up the cylinder axis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 14 -->
    <ScalarVariable name="load_torque" valueReference="13" description="Load torque against the rotation (speed_mode 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="30.0"/>
    </ScalarVariable>
    <!-- Index 15 -->
    <ScalarVariable name="load_speed_coefficient" valueReference="14" description="Load torque rise per rad/s above initial_speed (speed_mode 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- Index 16 -->
    <ScalarVariable name="crankcase_pressure" valueReference="15" description="Pressure under the piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" start="101325.0"/>
    </ScalarVariable>
    <!-- Index 17 -->
    <ScalarVariable name="gravity" valueReference="16" description="Gravity along -z (cylinder vertical); 0 for none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="9.81"/>
    </ScalarVariable>
    <!-- Index 18 -->
    <ScalarVariable name="compression_ratio" valueReference="17" description="Geometric compression ratio (pressure_model 1 and 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" start="8.0"/>
    </ScalarVariable>
    <!-- Index 19 -->
    <ScalarVariable name="gamma" valueReference="18" description="Ratio of specific heats of the charge" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" start="1.35"/>
    </ScalarVariable>
    <!-- Index 20 -->
    <ScalarVariable name="intake_pressure" valueReference="19" description="Cylinder pressure at intake-valve closure and during gas exchange" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" start="100000.0"/>
    </ScalarVariable>
    <!-- Index 21 -->
    <ScalarVariable name="intake_temperature" valueReference="20" description="Charge temperature at intake-valve closure" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" displayUnit="degC" min="0.0" start="320.0"/>
    </ScalarVariable>
    <!-- Index 22 -->
    <ScalarVariable name="fuel_energy" valueReference="21" description="Heat released per cycle by the Wiebe burn (pressure_model 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" min="0.0" start="500.0"/>
    </ScalarVariable>
    <!-- Index 23 -->
    <ScalarVariable name="combustion_start" valueReference="22" description="Start of combustion relative to firing TDC" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.2617993877991494"/>
    </ScalarVariable>
    <!-- Index 24 -->
    <ScalarVariable name="combustion_duration" valueReference="23" description="Wiebe burn duration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1.0471975511965976"/>
    </ScalarVariable>
    <!-- Index 25 -->
    <ScalarVariable name="wiebe_a" valueReference="24" description="Wiebe efficiency parameter a" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="5.0"/>
    </ScalarVariable>
    <!-- Index 26 -->
    <ScalarVariable name="wiebe_m" valueReference="25" description="Wiebe form factor m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="2.0"/>
    </ScalarVariable>
    <!-- Index 27 -->
    <ScalarVariable name="wall_temperature" valueReference="26" description="Combustion-chamber wall temperature (Woschni heat loss)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" displayUnit="degC" min="0.0" start="420.0"/>
    </ScalarVariable>
    <!-- Index 28 -->
    <ScalarVariable name="crankshaft_mass" valueReference="27" description="Crankshaft and flywheel mass (floating mains, main-bearing loads)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="g" min="0.0" start="100.2"/>
    </ScalarVariable>
    <!-- Index 29 -->
    <ScalarVariable name="crankshaft_transverse_inertia" valueReference="28" description="Crankshaft and flywheel inertia about a transverse axis through their centre of mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="1.5"/>
    </ScalarVariable>
    <!-- Index 30 -->
    <ScalarVariable name="crankshaft_cg_position" valueReference="29" description="Axial position of the crankshaft and flywheel centre of mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.15"/>
    </ScalarVariable>
    <!-- Index 31 -->
    <ScalarVariable name="main_bearing1_position" valueReference="30" description="Axial position of main bearing 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <!-- Index 32 -->
    <ScalarVariable name="main_bearing2_position" valueReference="31" description="Axial position of main bearing 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.12"/>
    </ScalarVariable>
    <!-- Index 33 -->
    <ScalarVariable name="crankpin_position" valueReference="32" description="Axial position of the crank pin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.06"/>
    </ScalarVariable>
    <!-- Index 34 -->
    <ScalarVariable name="max_step_angle" valueReference="33" description="Largest crank-angle increment of one internal integration step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="1e-6" max="0.1" start="0.004363323129985824"/>
    </ScalarVariable>
    <!-- Index 35 -->
    <ScalarVariable name="speed_mode" valueReference="0" description="0 prescribed constant speed, 1 speed from the torques" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- Index 36 -->
    <ScalarVariable name="pressure_model" valueReference="1" description="0 table from resources, 1 single-zone Wiebe, 2 motored" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <!-- Index 37 -->
    <ScalarVariable name="heat_transfer" valueReference="2" description="1 Woschni heat loss to the walls, 0 adiabatic" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- Index 38 -->
    <ScalarVariable name="floating_mains" valueReference="3" description="1 the crankshaft floats on the bearing-force inputs, 0 rigid mains" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- Index 39 -->
    <ScalarVariable name="bearing_evaluation_point" valueReference="4" description="Where the main-bearing forces and coefficients hold over a step: 0 at the journal motion the step starts from (a master that exchanges the connected values to a consistent point first), 1 at the bearing&lt;n&gt;_evaluated_* inputs (any master: connect them to the bearings&apos; evaluated_* outputs)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- Index 40 -->
    <ScalarVariable name="pressure_table" valueReference="0" description="CSV in the FMU&apos;s resources (crank_angle_deg, pressure_bar) for pressure_model 0" causality="parameter" variability="fixed" initial="exact">
      <String start="ricardo_e6.csv"/>
    </ScalarVariable>
    <!-- Index 41 -->
    <ScalarVariable name="piston_friction_force" valueReference="34" description="Axial friction force on the piston (+z, towards the head)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- Index 42 -->
    <ScalarVariable name="bearing_friction_torque" valueReference="35" description="Sum of the bearing friction torques on the crank, positive in the direction of rotation" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 43 -->
    <ScalarVariable name="bearing1_force_x" valueReference="36" description="Film force on main journal 1, main-bearing frame x (floating mains)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- Index 44 -->
    <ScalarVariable name="bearing1_force_y" valueReference="37" description="Film force on main journal 1, main-bearing frame y" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- Index 45 -->
    <ScalarVariable name="bearing2_force_x" valueReference="38" description="Film force on main journal 2, main-bearing frame x" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- Index 46 -->
    <ScalarVariable name="bearing2_force_y" valueReference="39" description="Film force on main journal 2, main-bearing frame y" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- Index 47 -->
    <ScalarVariable name="crank_angle" valueReference="40" description="Crank angle (unwrapped), 0 at firing TDC" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 48 -->
    <ScalarVariable name="cycle_angle" valueReference="41" description="crank_angle mod 4 pi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 49 -->
    <ScalarVariable name="crank_speed" valueReference="42" description="Crank angular speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- Index 50 -->
    <ScalarVariable name="crank_acceleration" valueReference="43" description="Crank angular acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- Index 51 -->
    <ScalarVariable name="piston_position" valueReference="44" description="Height of the gudgeon-pin axis above the crank axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 52 -->
    <ScalarVariable name="piston_velocity" valueReference="45" description="d(piston_position)/dt, positive moving up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- Index 53 -->
    <ScalarVariable name="piston_acceleration" valueReference="46" description="d(piston_velocity)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 54 -->
    <ScalarVariable name="conrod_angle" valueReference="47" description="Con-rod angle from the cylinder axis, positive with the small end towards the thrust side" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 55 -->
    <ScalarVariable name="conrod_angular_velocity" valueReference="48" description="Con-rod angular velocity in the crank&apos;s sense of rotation" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- Index 56 -->
    <ScalarVariable name="cylinder_pressure" valueReference="49" description="Cylinder gas pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- Index 57 -->
    <ScalarVariable name="gas_force" valueReference="50" description="Gas force on the piston along z (negative: pushing down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 58 -->
    <ScalarVariable name="side_force" valueReference="51" description="Lateral force of the con-rod on the piston, positive towards the thrust side" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 59 -->
    <ScalarVariable name="conrod_force" valueReference="52" description="Force along the con-rod at the small end, positive in compression" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 60 -->
    <ScalarVariable name="crankpin_load_x" valueReference="53" description="Con-rod force on the crank pin, crank frame, radial (axis to pin)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 61 -->
    <ScalarVariable name="crankpin_load_y" valueReference="54" description="Con-rod force on the crank pin, crank frame, tangential (direction of rotation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 62 -->
    <ScalarVariable name="crankpin_load_rod_x" valueReference="55" description="Con-rod force on the crank pin, con-rod frame, along the rod towards the small end" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 63 -->
    <ScalarVariable name="crankpin_load_rod_y" valueReference="56" description="Con-rod force on the crank pin, con-rod frame, across the rod" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 64 -->
    <ScalarVariable name="main_bearing_load_x" valueReference="57" description="Load the crankshaft puts on both main bearings (rod force and weight), main-bearing frame x (up the cylinder axis)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 65 -->
    <ScalarVariable name="main_bearing_load_y" valueReference="58" description="The same, main-bearing frame y (towards the anti-thrust side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 66 -->
    <ScalarVariable name="main_bearing1_load_x" valueReference="59" description="Share of main bearing 1 (lever rule), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 67 -->
    <ScalarVariable name="main_bearing1_load_y" valueReference="60" description="Share of main bearing 1, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 68 -->
    <ScalarVariable name="main_bearing2_load_x" valueReference="61" description="Share of main bearing 2, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 69 -->
    <ScalarVariable name="main_bearing2_load_y" valueReference="62" description="Share of main bearing 2, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 70 -->
    <ScalarVariable name="indicated_torque" valueReference="63" description="Torque of the gas force on the crank" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 71 -->
    <ScalarVariable name="applied_load_torque" valueReference="64" description="Load torque acting (0 in speed_mode 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 72 -->
    <ScalarVariable name="journal1_x" valueReference="65" description="Main journal 1 centre, main-bearing frame x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 73 -->
    <ScalarVariable name="journal1_y" valueReference="66" description="Main journal 1 centre, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 74 -->
    <ScalarVariable name="journal1_vx" valueReference="67" description="Main journal 1 velocity, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- Index 75 -->
    <ScalarVariable name="journal1_vy" valueReference="68" description="Main journal 1 velocity, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- Index 76 -->
    <ScalarVariable name="journal2_x" valueReference="69" description="Main journal 2 centre, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 77 -->
    <ScalarVariable name="journal2_y" valueReference="70" description="Main journal 2 centre, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- Index 78 -->
    <ScalarVariable name="journal2_vx" valueReference="71" description="Main journal 2 velocity, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- Index 79 -->
    <ScalarVariable name="journal2_vy" valueReference="72" description="Main journal 2 velocity, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- Index 80 -->
    <ScalarVariable name="kinetic_energy" valueReference="73" description="Kinetic energy of the crank train" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- Index 81 -->
    <ScalarVariable name="potential_energy" valueReference="74" description="Potential energy of gravity" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- Index 82 -->
    <ScalarVariable name="external_work" valueReference="75" description="Work done since the start by gas, friction, load and bearing forces" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- Index 83 -->
    <ScalarVariable name="ring_friction_force" valueReference="76" description="Axial friction force of the ring pack on the piston (+z), added to piston_friction_force" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- Index 84 -->
    <ScalarVariable name="bearing1_friction_torque" valueReference="77" description="Friction torque of main bearing 1 on the crank, in the direction of rotation, added to bearing_friction_torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 85 -->
    <ScalarVariable name="bearing2_friction_torque" valueReference="78" description="Friction torque of main bearing 2 on the crank, added to bearing_friction_torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 86 -->
    <ScalarVariable name="crankpin_friction_torque" valueReference="79" description="Friction torque of the big-end bearing on the crank pin, added to bearing_friction_torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 87 -->
    <ScalarVariable name="bearing1_stiffness_xx" valueReference="81" description="Main-bearing film coefficient (K = -dF/dx, C = -dF/dv, bearing frame) at the fed-back force; 0 holds the force over the step" causality="input" variability="continuous">
      <Real unit="N/m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 88 -->
    <ScalarVariable name="bearing1_stiffness_xy" valueReference="82" description="Main-bearing film coefficient (K = -dF/dx, C = -dF/dv, bearing frame) at the fed-back force; 0 holds the force over the step" causality="input" variability="continuous">
      <Real unit="N/m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 89 -->
    <ScalarVariable name="bearing1_stiffness_yx" valueReference="83" description="Main-bearing film coefficient (K = -dF/dx, C = -dF/dv, bearing frame) at the fed-back force; 0 holds the force over the step" causality="input" variability="continuous">
      <Real unit="N/m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 90 -->
    <ScalarVariable name="bearing1_stiffness_yy" valueReference="84" description="Main-bearing film coefficient (K = -dF/dx, C = -dF/dv, bearing frame) at the fed-back force; 0 holds the force over the step" causality="input" variability="continuous">
      <Real unit="N/m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 91 -->
    <ScalarVariable name="bearing1_damping_xx" valueReference="85" description="Main-bearing film coefficient (K = -dF/dx, C = -dF/dv, bearing frame) at the fed-back force; 0 holds the force over the step" causality="input" variability="continuous">
      <Real unit="N.s/m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 92 -->
    <ScalarVariable name="bearing1_damping_xy" valueReference="86" description="Main-bearing film coefficient (K = -dF/dx, C = -dF/dv, bearing frame) at the fed-back force; 0 holds the force over the step" causality="input" variability="continuous">
      <Real unit="N.s/m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 93 -->
    <ScalarVariable name="bearing1_damping_yx" valueReference="87" description="Main-bearing film coefficient (K = -dF/dx, C = -dF/dv, bearing frame) at the fed-back force; 0 holds the force over the step" causality="input" variability="continuous">
      <Real unit="N.s/m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 94 -->
    <ScalarVariable name="bearing1_damping_yy" valueReference="88" description="Main-bearing film coefficient (K = -dF/dx, C = -dF/dv, bearing frame) at the fed-back force; 0 holds the force over the step" causality="input" variability="continuous">
      <Real unit="N.s/m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 95 -->
    <ScalarVariable name="bearing2_stiffness_xx" valueReference="89" description="Main-bearing film coefficient (K = -dF/dx, C = -dF/dv, bearing frame) at the fed-back force; 0 holds the force over the step" causality="input" variability="continuous">
      <Real unit="N/m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 96 -->
    <ScalarVariable name="bearing2_stiffness_xy" valueReference="90" description="Main-bearing film coefficient (K = -dF/dx, C = -dF/dv, bearing frame) at the fed-back force; 0 holds the force over the step" causality="input" variability="continuous">
      <Real unit="N/m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 97 -->
    <ScalarVariable name="bearing2_stiffness_yx" valueReference="91" description="Main-bearing film coefficient (K = -dF/dx, C = -dF/dv, bearing frame) at the fed-back force; 0 holds the force over the step" causality="input" variability="continuous">
      <Real unit="N/m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 98 -->
    <ScalarVariable name="bearing2_stiffness_yy" valueReference="92" description="Main-bearing film coefficient (K = -dF/dx, C = -dF/dv, bearing frame) at the fed-back force; 0 holds the force over the step" causality="input" variability="continuous">
      <Real unit="N/m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 99 -->
    <ScalarVariable name="bearing2_damping_xx" valueReference="93" description="Main-bearing film coefficient (K = -dF/dx, C = -dF/dv, bearing frame) at the fed-back force; 0 holds the force over the step" causality="input" variability="continuous">
      <Real unit="N.s/m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 100 -->
    <ScalarVariable name="bearing2_damping_xy" valueReference="94" description="Main-bearing film coefficient (K = -dF/dx, C = -dF/dv, bearing frame) at the fed-back force; 0 holds the force over the step" causality="input" variability="continuous">
      <Real unit="N.s/m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 101 -->
    <ScalarVariable name="bearing2_damping_yx" valueReference="95" description="Main-bearing film coefficient (K = -dF/dx, C = -dF/dv, bearing frame) at the fed-back force; 0 holds the force over the step" causality="input" variability="continuous">
      <Real unit="N.s/m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 102 -->
    <ScalarVariable name="bearing2_damping_yy" valueReference="96" description="Main-bearing film coefficient (K = -dF/dx, C = -dF/dv, bearing frame) at the fed-back force; 0 holds the force over the step" causality="input" variability="continuous">
      <Real unit="N.s/m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 103 -->
    <ScalarVariable name="crankpin_relative_speed" valueReference="80" description="Crank speed relative to the con-rod (the crank pin&apos;s journal speed in the con-rod frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- Index 104 -->
    <ScalarVariable name="bearing1_evaluated_x" valueReference="97" description="Main-journal motion at which the bearing&apos;s fed-back force and coefficients hold, main-bearing frame (bearing_evaluation_point 1)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="um" start="0.0"/>
    </ScalarVariable>
    <!-- Index 105 -->
    <ScalarVariable name="bearing1_evaluated_y" valueReference="98" description="Main-journal motion at which the bearing&apos;s fed-back force and coefficients hold, main-bearing frame (bearing_evaluation_point 1)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="um" start="0.0"/>
    </ScalarVariable>
    <!-- Index 106 -->
    <ScalarVariable name="bearing1_evaluated_vx" valueReference="99" description="Main-journal motion at which the bearing&apos;s fed-back force and coefficients hold, main-bearing frame (bearing_evaluation_point 1)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 107 -->
    <ScalarVariable name="bearing1_evaluated_vy" valueReference="100" description="Main-journal motion at which the bearing&apos;s fed-back force and coefficients hold, main-bearing frame (bearing_evaluation_point 1)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 108 -->
    <ScalarVariable name="bearing2_evaluated_x" valueReference="101" description="Main-journal motion at which the bearing&apos;s fed-back force and coefficients hold, main-bearing frame (bearing_evaluation_point 1)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="um" start="0.0"/>
    </ScalarVariable>
    <!-- Index 109 -->
    <ScalarVariable name="bearing2_evaluated_y" valueReference="102" description="Main-journal motion at which the bearing&apos;s fed-back force and coefficients hold, main-bearing frame (bearing_evaluation_point 1)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="um" start="0.0"/>
    </ScalarVariable>
    <!-- Index 110 -->
    <ScalarVariable name="bearing2_evaluated_vx" valueReference="103" description="Main-journal motion at which the bearing&apos;s fed-back force and coefficients hold, main-bearing frame (bearing_evaluation_point 1)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 111 -->
    <ScalarVariable name="bearing2_evaluated_vy" valueReference="104" description="Main-journal motion at which the bearing&apos;s fed-back force and coefficients hold, main-bearing frame (bearing_evaluation_point 1)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 112 -->
    <ScalarVariable name="crankpin_load_rod_rate_x" valueReference="105" description="d(crankpin_load_rod_x)/dt along the motion, the inputs held" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/s"/>
    </ScalarVariable>
    <!-- Index 113 -->
    <ScalarVariable name="crankpin_load_rod_rate_y" valueReference="106" description="d(crankpin_load_rod_y)/dt along the motion, the inputs held" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/s"/>
    </ScalarVariable>
    <!-- Index 114 -->
    <ScalarVariable name="output_time" valueReference="107" description="The time at which the outputs hold, for a receiver that continues an output by its rate (connect to the big end&apos;s load_time)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies="41 42 83 84 85 86"/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies="41 42 83 84 85 86"/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies="41 42 83 84 85 86"/>
      <Unknown index="59" dependencies="41 42 83 84 85 86"/>
      <Unknown index="60" dependencies="41 42 83 84 85 86"/>
      <Unknown index="61" dependencies="41 42 83 84 85 86"/>
      <Unknown index="62" dependencies="41 42 83 84 85 86"/>
      <Unknown index="63" dependencies="41 42 83 84 85 86"/>
      <Unknown index="64" dependencies="41 42 83 84 85 86"/>
      <Unknown index="65" dependencies="41 42 83 84 85 86"/>
      <Unknown index="66" dependencies="41 42 83 84 85 86"/>
      <Unknown index="67" dependencies="41 42 83 84 85 86"/>
      <Unknown index="68" dependencies="41 42 83 84 85 86"/>
      <Unknown index="69" dependencies="41 42 83 84 85 86"/>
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
      <Unknown index="103" dependencies=""/>
      <Unknown index="112" dependencies="41 42 83 84 85 86"/>
      <Unknown index="113" dependencies="41 42 83 84 85 86"/>
      <Unknown index="114" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 83 84 85 86"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 83 84 85 86"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 83 84 85 86"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 83 84 85 86"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 83 84 85 86"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 83 84 85 86"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 83 84 85 86"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 83 84 85 86"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 83 84 85 86"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 83 84 85 86"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 83 84 85 86"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 83 84 85 86"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 83 84 85 86"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 83 84 85 86"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 83 84 85 86"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 83 84 85 86"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
