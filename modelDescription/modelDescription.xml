<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RailVehicle" guid="{cb7576cb-f2d7-86a8-9e9d-966d64a3d42f}" description="Nonlinear lateral dynamics (hunting) of a high-speed railway vehicle with two bogies and four wheelsets on a curved track under aerodynamic load (Wu, Zeng, Lai &amp; Yu, Vehicle System Dynamics 2019; Appendix A): inputs running speed and crosswind, outputs the wheelsets' lateral displacements and yaw angles" author="railhunt contributors" version="0.1.0" copyright="Copyright (c) 2026 The railhunt authors" license="MIT (profiles: Apache-2.0, see resources/profiles)" generationTool="railhunt 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="RailVehicle" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="mrad" factor="1000.0"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="ContactModelKind" description="contact model of the tabulated wheel-rail contact functions">
      <Enumeration>
        <Item name="rigid" value="1" description="rigid contact: the highest interference point, with jumps at two-point contact"/>
        <Item name="quasi_elastic" value="2" description="quasi-elastic contact under the reference load: continuous contact functions"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TrackKind" description="kind of track">
      <Enumeration>
        <Item name="straight" value="1" description="straight level track"/>
        <Item name="circular" value="2" description="the circular curve track.radius, track.superelevation everywhere"/>
        <Item name="transition" value="3" description="lead-in straight, entry transition, circular curve, optional exit transition"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TransitionShape" description="ramp shape of curvature and superelevation along a transition">
      <Enumeration>
        <Item name="linear" value="1" description="clothoid: curvature and superelevation linear in the arc length"/>
        <Item name="bloss" value="2" description="Bloss curve: fraction 3x^2 - 2x^3 of the full curve"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="AeroCase" description="aerodynamic coefficients on the car body (paper Eq. (11))">
      <Enumeration>
        <Item name="no_aero" value="1" description="aerodynamic effects not considered"/>
        <Item name="positive_lift" value="2" description="lift only, C_L = 0.11563 (paper 4.1), held constant"/>
        <Item name="negative_lift" value="3" description="lift only, C_L = -0.12441 (paper 4.1), held constant"/>
        <Item name="centrifugal_10_7" value="4" description="Table 2, centrifugal crosswind 10.7 m/s, coefficients held constant"/>
        <Item name="centrifugal_5_4" value="5" description="Table 2, centrifugal crosswind 5.4 m/s, coefficients held constant"/>
        <Item name="centripetal_5_4" value="6" description="Table 2, centripetal crosswind -5.4 m/s, coefficients held constant"/>
        <Item name="centripetal_10_7" value="7" description="Table 2, centripetal crosswind -10.7 m/s, coefficients held constant"/>
        <Item name="crosswind_table" value="8" description="Table 2 interpolated in the relative-wind yaw angle atan(wind.v/vehicle.v)"/>
        <Item name="custom" value="9" description="the constant coefficients aero.coefficients.*"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="MomentSigns" description="how the roll and yaw moment coefficients map onto the body axes">
      <Enumeration>
        <Item name="table2" value="1" description="Table 2 read physically: M_x = -q A L C_Mx, M_z = -q A L C_Mz"/>
        <Item name="body_axes" value="2" description="coefficients as right-handed body-axis components: M = +q A L C"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="IntegratorMethod" description="time integration method">
      <Enumeration>
        <Item name="rk4" value="1" description="classical Runge-Kutta, fixed step integrator.step"/>
        <Item name="dormand_prince" value="2" description="Dormand-Prince 5(4) with error control (integrator.*_tolerance, *_step)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings: the results can be used but something is not quite right (always reported)"/>
    <Category name="logStatusDiscard" description="Discarded communication steps (a physical failure inside the step) and status queries that cannot be answered (always reported)"/>
    <Category name="logStatusError" description="Errors: misuse of the FMI interface (wrong state, NULL pointers, bad value references, NaN) and model failures (always reported)"/>
    <Category name="logStatusFatal" description="Fatal errors: an internal fault; the instance can only be freed (always reported)"/>
    <Category name="logCalls" description="Trace of every FMI function call with its arguments (debug logging)"/>
    <Category name="logAll" description="All categories"/>
    <Category name="logInitialization" description="the initial state: model build, quasi-static start, disturbance"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="2.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="vehicle.v" valueReference="1" description="V: running speed, held over each communication step, or moving at its derivative if one is set (fmi2SetRealInputDerivatives, first order; then also dV/dt)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" min="0.1" max="150.0" nominal="69.44444444444444" start="69.44444444444444"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.axle_load" valueReference="109" description="W: static axle load (Appendix B); informative, the static loads follow from the masses" causality="parameter" variability="fixed">
      <Real unit="N" min="1.0" start="110000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.gravity" valueReference="110" description="g: acceleration of gravity (standard gravity)" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0.1" start="9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.wheelset.mass" valueReference="111" description="m_w: wheelset mass (Appendix B)" causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" start="1780.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.wheelset.roll_inertia" valueReference="112" description="I_wx: wheelset roll moment of inertia" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.01" start="967.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.wheelset.spin_inertia" valueReference="113" description="I_wy: wheelset spin moment of inertia about the axle (gyroscopic terms of (A2), Eq. (10))" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.01" start="118.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.wheelset.yaw_inertia" valueReference="114" description="I_wz: wheelset yaw moment of inertia" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.01" start="967.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.wheelset.nominal_radius" valueReference="115" description="R0: nominal rolling radius in (A1), (A2)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" start="0.43"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.bogie_frame.mass" valueReference="116" description="m_t: bogie frame mass" causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" start="3300.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.bogie_frame.roll_inertia" valueReference="117" description="I_tx: frame roll moment of inertia" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.01" start="2673.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.bogie_frame.pitch_inertia" valueReference="118" description="I_ty: frame pitch moment of inertia" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.01" start="1807.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.bogie_frame.yaw_inertia" valueReference="119" description="I_tz: frame yaw moment of inertia" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.01" start="3300.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.bogie_frame.cg_height_above_rail" valueReference="120" description="height of the frame's centre of gravity above the rail plane (lever arm of the cant acceleration in (A3))" causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" start="0.494"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.car_body.mass" valueReference="121" description="m_c: car body mass" causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" start="31374.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.car_body.roll_inertia" valueReference="122" description="I_cx: car body roll moment of inertia" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.01" start="120800.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.car_body.pitch_inertia" valueReference="123" description="I_cy: car body pitch moment of inertia" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.01" start="1555000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.car_body.yaw_inertia" valueReference="124" description="I_cz: car body yaw moment of inertia" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.01" start="1467400.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.car_body.cg_height_above_rail" valueReference="125" description="h_c: height of the car body's centre of gravity above the rail plane (lever arm in (A8))" causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" start="1.504"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.primary.longitudinal_stiffness" valueReference="126" description="k_px: primary longitudinal stiffness per axle box" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1.0" start="13700000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.primary.frame_pitch_longitudinal_stiffness" valueReference="127" description="k_px1: primary longitudinal stiffness per axle box resisting frame pitch in (A7)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1.0" start="13700000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.primary.lateral_stiffness" valueReference="128" description="k_py: primary lateral stiffness per axle box" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1.0" start="5490000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.primary.vertical_stiffness" valueReference="129" description="k_pz: primary vertical stiffness per axle box" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1.0" start="1176000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.primary.vertical_damping" valueReference="130" description="c_pz: primary vertical damping per axle box" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" start="19600.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.primary.half_width" valueReference="131" description="d_zx: half the lateral distance between the axle boxes" causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.primary.half_wheelbase" valueReference="132" description="l_t: half the wheelbase of a bogie" causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" start="0.75"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.primary.distance_below_frame_cg" valueReference="133" description="h_tz: primary suspension below the frame's centre of gravity" causality="parameter" variability="fixed">
      <Real unit="m" start="0.064"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary.longitudinal_stiffness" valueReference="134" description="k_tx1: secondary longitudinal stiffness per air spring" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1.0" start="1597000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary.lateral_stiffness" valueReference="135" description="k_ty1: secondary lateral stiffness per air spring" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1.0" start="1597000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary.vertical_stiffness" valueReference="136" description="k_tz1: secondary vertical stiffness per air spring" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1.0" start="990000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary.vertical_damping" valueReference="137" description="c_tz: secondary vertical damping per air spring (not in the paper's equations; 0 reproduces them)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" start="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary.lateral_damping" valueReference="138" description="c_ty1: secondary lateral damping per air spring, in parallel with k_ty1 (Fig. 1 item 4; not in the paper's equations, 0 reproduces them)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary.half_width" valueReference="139" description="d_kh: half the lateral distance between the air springs" causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" start="1.23"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary.height_above_frame_cg" valueReference="140" description="h_tk: secondary suspension above the frame's centre of gravity" causality="parameter" variability="fixed">
      <Real unit="m" start="0.39"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary.distance_below_car_body_cg" valueReference="141" description="h_ck: secondary suspension below the car body's centre of gravity" causality="parameter" variability="fixed">
      <Real unit="m" start="0.62"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary.half_bogie_distance" valueReference="142" description="l_c: half the distance between the bogie centres" causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" start="8.75"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary.lateral_damper.series_stiffness" valueReference="143" description="k_ty2: stiffness in series with the lateral damper (A13)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1.0" start="34300000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary.lateral_damper.damping" valueReference="144" description="c_ty2: lateral damper coefficient (must be &gt; 0)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="1.0" start="118000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary.lateral_damper.height_above_frame_cg" valueReference="145" description="h_th: lateral damper's frame end above the frame's centre of gravity" causality="parameter" variability="fixed">
      <Real unit="m" start="0.281"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary.lateral_damper.distance_below_car_body_cg" valueReference="146" description="h_ch: lateral damper's car-body end below the car body's centre of gravity" causality="parameter" variability="fixed">
      <Real unit="m" start="0.201"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary.yaw_damper.series_stiffness" valueReference="147" description="k_sx: stiffness in series with each yaw damper (A14)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1.0" start="8820000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary.yaw_damper.damping" valueReference="148" description="c_sx: yaw damper coefficient (must be &gt; 0)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="1.0" start="289000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary.yaw_damper.half_width" valueReference="149" description="d_sx: half the lateral distance between the yaw dampers" causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" start="1.35"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary.yaw_damper.height_above_frame_cg" valueReference="150" description="h_ts: yaw damper's frame end above the frame's centre of gravity" causality="parameter" variability="fixed">
      <Real unit="m" start="0.39"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary.yaw_damper.distance_below_car_body_cg" valueReference="151" description="h_cs: yaw damper's car-body end below the car body's centre of gravity" causality="parameter" variability="fixed">
      <Real unit="m" start="0.62"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.track_gauge.half_contact_distance" valueReference="152" description="d0: half the lateral distance between the nominal contact points" causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" start="0.7465"/>
    </ScalarVariable>
    <ScalarVariable name="wind.v" valueReference="2" description="U: crosswind speed perpendicular to the track, + = centrifugal = towards +y (the outer rail of a right-hand curve), held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].y" valueReference="3" description="y_w1: lateral displacement of the front wheelset of the front bogie from the track centre line, in the canted track plane (+ = left)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].psi" valueReference="4" description="ψ_w1: yaw angle of the front wheelset of the front bogie relative to the local track tangent (+ = nose to the left)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].y_dot" valueReference="5" description="dy_w1/dt: rate of the lateral displacement of the front wheelset of the front bogie from the track centre line, in the canted track plane" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].psi_dot" valueReference="6" description="dψ_w1/dt: rate of the yaw angle of the front wheelset of the front bogie relative to the local track tangent" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].left.normal_force" valueReference="56" description="N: normal force of the wheel-rail contact; left wheel of wheelset 1" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].left.lateral_force" valueReference="57" description="Q: lateral force of the wheel on the rail in the track plane, + = outwards (away from the track centre); left wheel of wheelset 1" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].left.vertical_force" valueReference="58" description="P: force of the wheel on the rail normal to the track plane, + = downwards; left wheel of wheelset 1" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].left.derailment_quotient" valueReference="59" description="Q/P: derailment quotient (0 for a lifted wheel); left wheel of wheelset 1" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].left.unloading" valueReference="60" description="(P0 - P)/P0: wheel unloading against the static wheel load P0; 1 = fully unloaded; left wheel of wheelset 1" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].right.normal_force" valueReference="61" description="N: normal force of the wheel-rail contact; right wheel of wheelset 1" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].right.lateral_force" valueReference="62" description="Q: lateral force of the wheel on the rail in the track plane, + = outwards (away from the track centre); right wheel of wheelset 1" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].right.vertical_force" valueReference="63" description="P: force of the wheel on the rail normal to the track plane, + = downwards; right wheel of wheelset 1" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].right.derailment_quotient" valueReference="64" description="Q/P: derailment quotient (0 for a lifted wheel); right wheel of wheelset 1" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].right.unloading" valueReference="65" description="(P0 - P)/P0: wheel unloading against the static wheel load P0; 1 = fully unloaded; right wheel of wheelset 1" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].sum_of_guiding_forces" valueReference="96" description="Sum Y: lateral forces of both wheels on the rails in the track frame, + = to the left (EN 14363 sum of guiding forces); wheelset 1" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].frame_lateral_acceleration" valueReference="97" description="lateral acceleration of the bogie frame above the wheelset, relative to the track frame (EN 14363 simplified method); wheelset 1" causality="local" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].y" valueReference="7" description="y_w2: lateral displacement of the rear wheelset of the front bogie from the track centre line, in the canted track plane (+ = left)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].psi" valueReference="8" description="ψ_w2: yaw angle of the rear wheelset of the front bogie relative to the local track tangent (+ = nose to the left)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].y_dot" valueReference="9" description="dy_w2/dt: rate of the lateral displacement of the rear wheelset of the front bogie from the track centre line, in the canted track plane" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].psi_dot" valueReference="10" description="dψ_w2/dt: rate of the yaw angle of the rear wheelset of the front bogie relative to the local track tangent" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].left.normal_force" valueReference="66" description="N: normal force of the wheel-rail contact; left wheel of wheelset 2" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].left.lateral_force" valueReference="67" description="Q: lateral force of the wheel on the rail in the track plane, + = outwards (away from the track centre); left wheel of wheelset 2" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].left.vertical_force" valueReference="68" description="P: force of the wheel on the rail normal to the track plane, + = downwards; left wheel of wheelset 2" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].left.derailment_quotient" valueReference="69" description="Q/P: derailment quotient (0 for a lifted wheel); left wheel of wheelset 2" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].left.unloading" valueReference="70" description="(P0 - P)/P0: wheel unloading against the static wheel load P0; 1 = fully unloaded; left wheel of wheelset 2" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].right.normal_force" valueReference="71" description="N: normal force of the wheel-rail contact; right wheel of wheelset 2" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].right.lateral_force" valueReference="72" description="Q: lateral force of the wheel on the rail in the track plane, + = outwards (away from the track centre); right wheel of wheelset 2" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].right.vertical_force" valueReference="73" description="P: force of the wheel on the rail normal to the track plane, + = downwards; right wheel of wheelset 2" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].right.derailment_quotient" valueReference="74" description="Q/P: derailment quotient (0 for a lifted wheel); right wheel of wheelset 2" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].right.unloading" valueReference="75" description="(P0 - P)/P0: wheel unloading against the static wheel load P0; 1 = fully unloaded; right wheel of wheelset 2" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].sum_of_guiding_forces" valueReference="98" description="Sum Y: lateral forces of both wheels on the rails in the track frame, + = to the left (EN 14363 sum of guiding forces); wheelset 2" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].frame_lateral_acceleration" valueReference="99" description="lateral acceleration of the bogie frame above the wheelset, relative to the track frame (EN 14363 simplified method); wheelset 2" causality="local" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].y" valueReference="11" description="y_w3: lateral displacement of the front wheelset of the rear bogie from the track centre line, in the canted track plane (+ = left)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].psi" valueReference="12" description="ψ_w3: yaw angle of the front wheelset of the rear bogie relative to the local track tangent (+ = nose to the left)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].y_dot" valueReference="13" description="dy_w3/dt: rate of the lateral displacement of the front wheelset of the rear bogie from the track centre line, in the canted track plane" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].psi_dot" valueReference="14" description="dψ_w3/dt: rate of the yaw angle of the front wheelset of the rear bogie relative to the local track tangent" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].left.normal_force" valueReference="76" description="N: normal force of the wheel-rail contact; left wheel of wheelset 3" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].left.lateral_force" valueReference="77" description="Q: lateral force of the wheel on the rail in the track plane, + = outwards (away from the track centre); left wheel of wheelset 3" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].left.vertical_force" valueReference="78" description="P: force of the wheel on the rail normal to the track plane, + = downwards; left wheel of wheelset 3" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].left.derailment_quotient" valueReference="79" description="Q/P: derailment quotient (0 for a lifted wheel); left wheel of wheelset 3" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].left.unloading" valueReference="80" description="(P0 - P)/P0: wheel unloading against the static wheel load P0; 1 = fully unloaded; left wheel of wheelset 3" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].right.normal_force" valueReference="81" description="N: normal force of the wheel-rail contact; right wheel of wheelset 3" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].right.lateral_force" valueReference="82" description="Q: lateral force of the wheel on the rail in the track plane, + = outwards (away from the track centre); right wheel of wheelset 3" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].right.vertical_force" valueReference="83" description="P: force of the wheel on the rail normal to the track plane, + = downwards; right wheel of wheelset 3" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].right.derailment_quotient" valueReference="84" description="Q/P: derailment quotient (0 for a lifted wheel); right wheel of wheelset 3" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].right.unloading" valueReference="85" description="(P0 - P)/P0: wheel unloading against the static wheel load P0; 1 = fully unloaded; right wheel of wheelset 3" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].sum_of_guiding_forces" valueReference="100" description="Sum Y: lateral forces of both wheels on the rails in the track frame, + = to the left (EN 14363 sum of guiding forces); wheelset 3" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].frame_lateral_acceleration" valueReference="101" description="lateral acceleration of the bogie frame above the wheelset, relative to the track frame (EN 14363 simplified method); wheelset 3" causality="local" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].y" valueReference="15" description="y_w4: lateral displacement of the rear wheelset of the rear bogie from the track centre line, in the canted track plane (+ = left)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].psi" valueReference="16" description="ψ_w4: yaw angle of the rear wheelset of the rear bogie relative to the local track tangent (+ = nose to the left)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].y_dot" valueReference="17" description="dy_w4/dt: rate of the lateral displacement of the rear wheelset of the rear bogie from the track centre line, in the canted track plane" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].psi_dot" valueReference="18" description="dψ_w4/dt: rate of the yaw angle of the rear wheelset of the rear bogie relative to the local track tangent" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].left.normal_force" valueReference="86" description="N: normal force of the wheel-rail contact; left wheel of wheelset 4" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].left.lateral_force" valueReference="87" description="Q: lateral force of the wheel on the rail in the track plane, + = outwards (away from the track centre); left wheel of wheelset 4" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].left.vertical_force" valueReference="88" description="P: force of the wheel on the rail normal to the track plane, + = downwards; left wheel of wheelset 4" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].left.derailment_quotient" valueReference="89" description="Q/P: derailment quotient (0 for a lifted wheel); left wheel of wheelset 4" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].left.unloading" valueReference="90" description="(P0 - P)/P0: wheel unloading against the static wheel load P0; 1 = fully unloaded; left wheel of wheelset 4" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].right.normal_force" valueReference="91" description="N: normal force of the wheel-rail contact; right wheel of wheelset 4" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].right.lateral_force" valueReference="92" description="Q: lateral force of the wheel on the rail in the track plane, + = outwards (away from the track centre); right wheel of wheelset 4" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].right.vertical_force" valueReference="93" description="P: force of the wheel on the rail normal to the track plane, + = downwards; right wheel of wheelset 4" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].right.derailment_quotient" valueReference="94" description="Q/P: derailment quotient (0 for a lifted wheel); right wheel of wheelset 4" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].right.unloading" valueReference="95" description="(P0 - P)/P0: wheel unloading against the static wheel load P0; 1 = fully unloaded; right wheel of wheelset 4" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].sum_of_guiding_forces" valueReference="102" description="Sum Y: lateral forces of both wheels on the rails in the track frame, + = to the left (EN 14363 sum of guiding forces); wheelset 4" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].frame_lateral_acceleration" valueReference="103" description="lateral acceleration of the bogie frame above the wheelset, relative to the track frame (EN 14363 simplified method); wheelset 4" causality="local" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="frame[1].y" valueReference="19" description="y_t1: lateral displacement of the front bogie frame from the track centre line (+ = left)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="frame[1].z" valueReference="20" description="z_t1: vertical displacement of the front bogie frame from its static position (+ = up)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="frame[1].phi" valueReference="21" description="φ_t1: roll angle of the front bogie frame relative to the track plane (+ = left side up)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="frame[1].psi" valueReference="22" description="ψ_t1: yaw angle of the front bogie frame relative to the local track tangent (+ = nose to the left)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="frame[1].beta" valueReference="23" description="β_t1: pitch angle of the front bogie frame (+ = nose down)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="frame[1].y_dot" valueReference="34" description="dy_t1/dt: rate of the lateral displacement of the front bogie frame from the track centre line" causality="local" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="frame[1].z_dot" valueReference="35" description="dz_t1/dt: rate of the vertical displacement of the front bogie frame from its static position" causality="local" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="frame[1].phi_dot" valueReference="36" description="dφ_t1/dt: rate of the roll angle of the front bogie frame relative to the track plane" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="frame[1].psi_dot" valueReference="37" description="dψ_t1/dt: rate of the yaw angle of the front bogie frame relative to the local track tangent" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="frame[1].beta_dot" valueReference="38" description="dβ_t1/dt: rate of the pitch angle of the front bogie frame" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="frame[2].y" valueReference="24" description="y_t2: lateral displacement of the rear bogie frame from the track centre line (+ = left)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="frame[2].z" valueReference="25" description="z_t2: vertical displacement of the rear bogie frame from its static position (+ = up)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="frame[2].phi" valueReference="26" description="φ_t2: roll angle of the rear bogie frame relative to the track plane (+ = left side up)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="frame[2].psi" valueReference="27" description="ψ_t2: yaw angle of the rear bogie frame relative to the local track tangent (+ = nose to the left)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="frame[2].beta" valueReference="28" description="β_t2: pitch angle of the rear bogie frame (+ = nose down)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="frame[2].y_dot" valueReference="39" description="dy_t2/dt: rate of the lateral displacement of the rear bogie frame from the track centre line" causality="local" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="frame[2].z_dot" valueReference="40" description="dz_t2/dt: rate of the vertical displacement of the rear bogie frame from its static position" causality="local" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="frame[2].phi_dot" valueReference="41" description="dφ_t2/dt: rate of the roll angle of the rear bogie frame relative to the track plane" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="frame[2].psi_dot" valueReference="42" description="dψ_t2/dt: rate of the yaw angle of the rear bogie frame relative to the local track tangent" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="frame[2].beta_dot" valueReference="43" description="dβ_t2/dt: rate of the pitch angle of the rear bogie frame" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.y" valueReference="29" description="y_c: lateral displacement of the car body from the track centre line (+ = left)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.z" valueReference="30" description="z_c: vertical displacement of the car body from its static position (+ = up)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.phi" valueReference="31" description="φ_c: roll angle of the car body relative to the track plane (+ = left side up)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.psi" valueReference="32" description="ψ_c: yaw angle of the car body relative to the local track tangent (+ = nose to the left)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.beta" valueReference="33" description="β_c: pitch angle of the car body (+ = nose down)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.y_dot" valueReference="44" description="dy_c/dt: rate of the lateral displacement of the car body from the track centre line" causality="local" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.z_dot" valueReference="45" description="dz_c/dt: rate of the vertical displacement of the car body from its static position" causality="local" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.phi_dot" valueReference="46" description="dφ_c/dt: rate of the roll angle of the car body relative to the track plane" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.psi_dot" valueReference="47" description="dψ_c/dt: rate of the yaw angle of the car body relative to the local track tangent" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.beta_dot" valueReference="48" description="dβ_c/dt: rate of the pitch angle of the car body" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.s" valueReference="55" description="s: distance travelled, the arc length of the car-body centre along the track (not one of the paper's 52 states; its rate is the speed)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="lateral_damper[1].y_h" valueReference="49" description="y_h1: lateral displacement of the massless point between the series spring and the secondary lateral damper of the front bogie, in the car body's track frame (+ = left)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="lateral_damper[2].y_h" valueReference="50" description="y_h2: the same point of the rear bogie's lateral damper" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_damper[1].left.y_s" valueReference="51" description="y_sL1: longitudinal displacement of the massless point between the series spring and the left yaw damper of the front bogie, in the car body's track frame (+ = forward)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_damper[1].right.y_s" valueReference="52" description="y_sR1: longitudinal displacement of the massless point between the series spring and the right yaw damper of the front bogie, in the car body's track frame (+ = forward)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_damper[2].left.y_s" valueReference="53" description="y_sL2: longitudinal displacement of the massless point between the series spring and the left yaw damper of the rear bogie, in the car body's track frame (+ = forward)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_damper[2].right.y_s" valueReference="54" description="y_sR2: longitudinal displacement of the massless point between the series spring and the right yaw damper of the rear bogie, in the car body's track frame (+ = forward)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="aero.side_force" valueReference="104" description="F_y_wind: aerodynamic side force on the car body along +y (A8)" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="aero.lift_force" valueReference="105" description="F_z_wind: aerodynamic lift on the car body, + = upwards (A9)" causality="local" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="aero.roll_moment" valueReference="106" description="M_x_wind: aerodynamic roll moment about +x, + = left side up (A10)" causality="local" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="aero.pitch_moment" valueReference="107" description="M_y_wind: aerodynamic pitch moment about +y, + = nose down (A12)" causality="local" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="aero.yaw_moment" valueReference="108" description="M_z_wind: aerodynamic yaw moment about +z, + = nose to the left (A11)" causality="local" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="aero.coefficients.lift" valueReference="179" description="C_L: lift coefficient, + = upwards (aero.case custom)" causality="parameter" variability="fixed">
      <Real unit="1" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero.coefficients.side" valueReference="180" description="C_C: side force coefficient, + = towards +y (aero.case custom)" causality="parameter" variability="fixed">
      <Real unit="1" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero.coefficients.roll" valueReference="181" description="C_Mx: roll moment coefficient (aero.case custom; sign per aero.moment_signs)" causality="parameter" variability="fixed">
      <Real unit="1" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero.coefficients.pitch" valueReference="182" description="C_My: pitch moment coefficient (aero.case custom)" causality="parameter" variability="fixed">
      <Real unit="1" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero.coefficients.yaw" valueReference="183" description="C_Mz: yaw moment coefficient (aero.case custom; sign per aero.moment_signs)" causality="parameter" variability="fixed">
      <Real unit="1" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero.air_density" valueReference="184" description="rho: air density (Eq. (11))" causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="0.1" max="2.0" start="1.225"/>
    </ScalarVariable>
    <ScalarVariable name="aero.reference_area" valueReference="185" description="A: reference area of the coefficients (Eq. (11))" causality="parameter" variability="fixed">
      <Real unit="m2" min="0.01" max="100.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero.reference_length" valueReference="186" description="L: reference length of the moment coefficients (Eq. (11))" causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" max="100.0" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero.case" valueReference="202" description="aerodynamic coefficients on the car body (paper 4.1, Table 2, Eq. (11))" causality="parameter" variability="fixed">
      <Enumeration declaredType="AeroCase" start="8"/>
    </ScalarVariable>
    <ScalarVariable name="aero.moment_signs" valueReference="203" description="sign convention of the roll and yaw moment coefficients" causality="parameter" variability="fixed">
      <Enumeration declaredType="MomentSigns" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="aero.case_number" valueReference="216" description="aerodynamic coefficients on the car body (paper 4.1, Table 2, Eq. (11)) as the Integer item value of AeroCase (aero.case); the same parameter as aero.case: setting either sets both (for importers that skip Enumeration variables, e.g. libcosim)" causality="parameter" variability="fixed">
      <Integer min="1" max="9" start="8"/>
    </ScalarVariable>
    <ScalarVariable name="aero.moment_signs_number" valueReference="217" description="sign convention of the roll and yaw moment coefficients as the Integer item value of MomentSigns (aero.moment_signs); the same parameter as aero.moment_signs: setting either sets both (for importers that skip Enumeration variables, e.g. libcosim)" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="contact.material.young_modulus" valueReference="153" description="E: Young's modulus of wheel and rail" causality="parameter" variability="fixed">
      <Real unit="Pa" min="1000000000.0" start="210000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="contact.material.poisson_ratio" valueReference="154" description="nu: Poisson's ratio of wheel and rail (below 0.5)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="0.4999" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="contact.material.shear_modulus" valueReference="155" description="G: shear modulus of wheel and rail (Eq. (4))" causality="parameter" variability="fixed">
      <Real unit="Pa" min="1000000000.0" start="80769230769.23077"/>
    </ScalarVariable>
    <ScalarVariable name="contact.friction_coefficient" valueReference="156" description="f: wheel-rail friction coefficient (Eq. (7)), in (0, 1]" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="1.0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="profiles.rail_file_inclination" valueReference="157" description="inclination (slope) that rail profile files already have; builtin rails know their own" causality="parameter" variability="fixed">
      <Real unit="1" min="-0.2" max="0.2" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="profiles.wheel_left" valueReference="207" description="left wheel profile: a file relative to the resources directory (or absolute), or a builtin name (LMA, S1002, R-UIC519-A/B/H/I)" causality="parameter" variability="fixed">
      <String start="profiles/lma_analytic_sections.txt"/>
    </ScalarVariable>
    <ScalarVariable name="profiles.wheel_right" valueReference="208" description="right wheel profile (as profiles.wheel_left)" causality="parameter" variability="fixed">
      <String start="profiles/lma_analytic_sections.txt"/>
    </ScalarVariable>
    <ScalarVariable name="profiles.rail_left" valueReference="209" description="left rail profile: a file relative to the resources directory (or absolute), or a builtin name (UIC60, S-UIC519-A)" causality="parameter" variability="fixed">
      <String start="profiles/MBench_UIC60_v3.prr"/>
    </ScalarVariable>
    <ScalarVariable name="profiles.rail_right" valueReference="210" description="right rail profile (as profiles.rail_left)" causality="parameter" variability="fixed">
      <String start="profiles/MBench_UIC60_v3.prr"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset_geometry.track_gauge" valueReference="158" description="track gauge between the gauge faces" causality="parameter" variability="fixed">
      <Real unit="m" min="0.5" max="2.0" start="1.435"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset_geometry.gauge_measuring_depth" valueReference="159" description="depth below the rail top at which the gauge is measured" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="0.05" start="0.014"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset_geometry.flange_back_spacing" valueReference="160" description="distance between the flange backs of the two wheels" causality="parameter" variability="fixed">
      <Real unit="m" min="0.4" max="2.0" start="1.353"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset_geometry.tape_circle_offset" valueReference="161" description="lateral distance from a wheel's flange back to its tape circle" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="0.2" start="0.07"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset_geometry.wheel_radius_left" valueReference="162" description="radius of the left wheel at its tape circle" causality="parameter" variability="fixed">
      <Real unit="m" min="0.1" max="1.0" start="0.43"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset_geometry.wheel_radius_right" valueReference="163" description="radius of the right wheel at its tape circle" causality="parameter" variability="fixed">
      <Real unit="m" min="0.1" max="1.0" start="0.43"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset_geometry.rail_inclination" valueReference="164" description="inclination of the rails in the track as a slope (1:40 = 0.025)" causality="parameter" variability="fixed">
      <Real unit="1" min="-0.2" max="0.2" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset_geometry.contact_model.axle_load" valueReference="165" description="W: reference axle load of the quasi-elastic contact table, (0, 1e6] N" causality="parameter" variability="fixed">
      <Real unit="N" min="1.0" max="1000000.0" start="110000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset_geometry.contact_model.left_load_share" valueReference="166" description="s: share of the reference load on the left wheel (quasi-elastic contact)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="0.9" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset_geometry.contact_model.young_modulus" valueReference="167" description="E: Young's modulus of the quasi-elastic contact table" causality="parameter" variability="fixed">
      <Real unit="Pa" min="1000000000.0" max="1000000000000.0" start="210000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset_geometry.contact_model.poisson_ratio" valueReference="168" description="nu: Poisson's ratio of the quasi-elastic contact table (below 0.5)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="0.4999" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset_geometry.contact_model.kind" valueReference="199" description="contact model of the tabulated contact functions" causality="parameter" variability="fixed">
      <Enumeration declaredType="ContactModelKind" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset_geometry.contact_model.kind_number" valueReference="213" description="contact model of the tabulated contact functions as the Integer item value of ContactModelKind (wheelset_geometry.contact_model.kind); the same parameter as wheelset_geometry.contact_model.kind: setting either sets both (for importers that skip Enumeration variables, e.g. libcosim)" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="contact_table.half_width" valueReference="169" description="largest lateral wheelset displacement tabulated on either side; beyond it a step is discarded" causality="parameter" variability="fixed">
      <Real unit="m" min="9.999999999999999e-6" max="0.05" start="0.012"/>
    </ScalarVariable>
    <ScalarVariable name="contact_table.step" valueReference="170" description="grid step of the contact table" causality="parameter" variability="fixed">
      <Real unit="m" min="1e-6" max="0.001" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="track.radius" valueReference="171" description="R: signed curve radius, + = curve to the right, |R| &gt;= 100 m (kinds circular, transition)" causality="parameter" variability="fixed">
      <Real unit="m" start="6000.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.superelevation" valueReference="172" description="h: height of the outer rail above the inner rail" causality="parameter" variability="fixed">
      <Real unit="m" min="-0.2" max="0.2" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="track.rail_centre_distance" valueReference="173" description="2 d0: distance between the rail centres over which the superelevation is measured" causality="parameter" variability="fixed">
      <Real unit="m" min="0.5" max="2.0" start="1.493"/>
    </ScalarVariable>
    <ScalarVariable name="track.lead_in" valueReference="174" description="straight from s = 0 to the entry transition (kind transition)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.entry_transition" valueReference="175" description="length of the entry transition (kind transition)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.exit_transition" valueReference="176" description="length of the exit transition (kind transition, track.curve_continues false)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.curve_length" valueReference="177" description="length of the circular curve (kind transition, track.curve_continues false)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.kind" valueReference="200" description="kind of track" causality="parameter" variability="fixed">
      <Enumeration declaredType="TrackKind" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="track.transition_shape" valueReference="201" description="ramp shape of the transitions (kind transition)" causality="parameter" variability="fixed">
      <Enumeration declaredType="TransitionShape" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="track.curve_continues" valueReference="205" description="the circular curve never ends (kind transition); false: curve_length, then the exit transition, then straight track" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="track.kind_number" valueReference="214" description="kind of track as the Integer item value of TrackKind (track.kind); the same parameter as track.kind: setting either sets both (for importers that skip Enumeration variables, e.g. libcosim)" causality="parameter" variability="fixed">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="track.transition_shape_number" valueReference="215" description="ramp shape of the transitions (kind transition) as the Integer item value of TransitionShape (track.transition_shape); the same parameter as track.transition_shape: setting either sets both (for importers that skip Enumeration variables, e.g. libcosim)" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[1].left.y" valueReference="219" description="lateral displacement of the rail under the wheel, + = to the left of wheelset 1 (left wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m" min="-0.05" max="0.05" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[1].left.z" valueReference="220" description="vertical displacement of the rail under the wheel, + = up of wheelset 1 (left wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m" min="-0.05" max="0.05" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[1].left.y_dot" valueReference="221" description="rate of the rail's lateral displacement under the wheel of wheelset 1 (left wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m/s" min="-5.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[1].left.z_dot" valueReference="222" description="rate of the rail's vertical displacement under the wheel of wheelset 1 (left wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m/s" min="-5.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[1].left.force_x" valueReference="223" description="longitudinal force of the wheel on its rail, + = forwards; left wheel of wheelset 1, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[1].left.force_y" valueReference="224" description="lateral force of the wheel on its rail, + = to the left; left wheel of wheelset 1, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[1].left.force_z" valueReference="225" description="vertical force of the wheel on its rail, + = up (negative while the wheel presses on the rail); left wheel of wheelset 1, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[1].right.y" valueReference="226" description="lateral displacement of the rail under the wheel, + = to the left of wheelset 1 (right wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m" min="-0.05" max="0.05" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[1].right.z" valueReference="227" description="vertical displacement of the rail under the wheel, + = up of wheelset 1 (right wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m" min="-0.05" max="0.05" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[1].right.y_dot" valueReference="228" description="rate of the rail's lateral displacement under the wheel of wheelset 1 (right wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m/s" min="-5.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[1].right.z_dot" valueReference="229" description="rate of the rail's vertical displacement under the wheel of wheelset 1 (right wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m/s" min="-5.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[1].right.force_x" valueReference="230" description="longitudinal force of the wheel on its rail, + = forwards; right wheel of wheelset 1, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[1].right.force_y" valueReference="231" description="lateral force of the wheel on its rail, + = to the left; right wheel of wheelset 1, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[1].right.force_z" valueReference="232" description="vertical force of the wheel on its rail, + = up (negative while the wheel presses on the rail); right wheel of wheelset 1, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[2].left.y" valueReference="233" description="lateral displacement of the rail under the wheel, + = to the left of wheelset 2 (left wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m" min="-0.05" max="0.05" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[2].left.z" valueReference="234" description="vertical displacement of the rail under the wheel, + = up of wheelset 2 (left wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m" min="-0.05" max="0.05" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[2].left.y_dot" valueReference="235" description="rate of the rail's lateral displacement under the wheel of wheelset 2 (left wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m/s" min="-5.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[2].left.z_dot" valueReference="236" description="rate of the rail's vertical displacement under the wheel of wheelset 2 (left wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m/s" min="-5.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[2].left.force_x" valueReference="237" description="longitudinal force of the wheel on its rail, + = forwards; left wheel of wheelset 2, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[2].left.force_y" valueReference="238" description="lateral force of the wheel on its rail, + = to the left; left wheel of wheelset 2, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[2].left.force_z" valueReference="239" description="vertical force of the wheel on its rail, + = up (negative while the wheel presses on the rail); left wheel of wheelset 2, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[2].right.y" valueReference="240" description="lateral displacement of the rail under the wheel, + = to the left of wheelset 2 (right wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m" min="-0.05" max="0.05" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[2].right.z" valueReference="241" description="vertical displacement of the rail under the wheel, + = up of wheelset 2 (right wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m" min="-0.05" max="0.05" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[2].right.y_dot" valueReference="242" description="rate of the rail's lateral displacement under the wheel of wheelset 2 (right wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m/s" min="-5.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[2].right.z_dot" valueReference="243" description="rate of the rail's vertical displacement under the wheel of wheelset 2 (right wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m/s" min="-5.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[2].right.force_x" valueReference="244" description="longitudinal force of the wheel on its rail, + = forwards; right wheel of wheelset 2, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[2].right.force_y" valueReference="245" description="lateral force of the wheel on its rail, + = to the left; right wheel of wheelset 2, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[2].right.force_z" valueReference="246" description="vertical force of the wheel on its rail, + = up (negative while the wheel presses on the rail); right wheel of wheelset 2, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[3].left.y" valueReference="247" description="lateral displacement of the rail under the wheel, + = to the left of wheelset 3 (left wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m" min="-0.05" max="0.05" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[3].left.z" valueReference="248" description="vertical displacement of the rail under the wheel, + = up of wheelset 3 (left wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m" min="-0.05" max="0.05" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[3].left.y_dot" valueReference="249" description="rate of the rail's lateral displacement under the wheel of wheelset 3 (left wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m/s" min="-5.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[3].left.z_dot" valueReference="250" description="rate of the rail's vertical displacement under the wheel of wheelset 3 (left wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m/s" min="-5.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[3].left.force_x" valueReference="251" description="longitudinal force of the wheel on its rail, + = forwards; left wheel of wheelset 3, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[3].left.force_y" valueReference="252" description="lateral force of the wheel on its rail, + = to the left; left wheel of wheelset 3, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[3].left.force_z" valueReference="253" description="vertical force of the wheel on its rail, + = up (negative while the wheel presses on the rail); left wheel of wheelset 3, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[3].right.y" valueReference="254" description="lateral displacement of the rail under the wheel, + = to the left of wheelset 3 (right wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m" min="-0.05" max="0.05" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[3].right.z" valueReference="255" description="vertical displacement of the rail under the wheel, + = up of wheelset 3 (right wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m" min="-0.05" max="0.05" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[3].right.y_dot" valueReference="256" description="rate of the rail's lateral displacement under the wheel of wheelset 3 (right wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m/s" min="-5.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[3].right.z_dot" valueReference="257" description="rate of the rail's vertical displacement under the wheel of wheelset 3 (right wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m/s" min="-5.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[3].right.force_x" valueReference="258" description="longitudinal force of the wheel on its rail, + = forwards; right wheel of wheelset 3, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[3].right.force_y" valueReference="259" description="lateral force of the wheel on its rail, + = to the left; right wheel of wheelset 3, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[3].right.force_z" valueReference="260" description="vertical force of the wheel on its rail, + = up (negative while the wheel presses on the rail); right wheel of wheelset 3, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[4].left.y" valueReference="261" description="lateral displacement of the rail under the wheel, + = to the left of wheelset 4 (left wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m" min="-0.05" max="0.05" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[4].left.z" valueReference="262" description="vertical displacement of the rail under the wheel, + = up of wheelset 4 (left wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m" min="-0.05" max="0.05" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[4].left.y_dot" valueReference="263" description="rate of the rail's lateral displacement under the wheel of wheelset 4 (left wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m/s" min="-5.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[4].left.z_dot" valueReference="264" description="rate of the rail's vertical displacement under the wheel of wheelset 4 (left wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m/s" min="-5.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[4].left.force_x" valueReference="265" description="longitudinal force of the wheel on its rail, + = forwards; left wheel of wheelset 4, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[4].left.force_y" valueReference="266" description="lateral force of the wheel on its rail, + = to the left; left wheel of wheelset 4, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[4].left.force_z" valueReference="267" description="vertical force of the wheel on its rail, + = up (negative while the wheel presses on the rail); left wheel of wheelset 4, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[4].right.y" valueReference="268" description="lateral displacement of the rail under the wheel, + = to the left of wheelset 4 (right wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m" min="-0.05" max="0.05" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[4].right.z" valueReference="269" description="vertical displacement of the rail under the wheel, + = up of wheelset 4 (right wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m" min="-0.05" max="0.05" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[4].right.y_dot" valueReference="270" description="rate of the rail's lateral displacement under the wheel of wheelset 4 (right wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m/s" min="-5.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[4].right.z_dot" valueReference="271" description="rate of the rail's vertical displacement under the wheel of wheelset 4 (right wheel), track frame, added to the irregularity; held over each communication step or moving at its derivative" causality="input" variability="continuous">
      <Real unit="m/s" min="-5.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[4].right.force_x" valueReference="272" description="longitudinal force of the wheel on its rail, + = forwards; right wheel of wheelset 4, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[4].right.force_y" valueReference="273" description="lateral force of the wheel on its rail, + = to the left; right wheel of wheelset 4, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.wheelset[4].right.force_z" valueReference="274" description="vertical force of the wheel on its rail, + = up (negative while the wheel presses on the rail); right wheel of wheelset 4, canted track frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="integrator.step" valueReference="178" description="step of the RK4 method (the paper: 1 ms); a communication step that is not a multiple ends with a shorter step" causality="parameter" variability="tunable">
      <Real unit="s" min="1e-6" max="0.1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="integrator.relative_tolerance" valueReference="187" description="relative tolerance per state of the adaptive method" causality="parameter" variability="tunable">
      <Real unit="1" min="1e-12" max="0.1" start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="integrator.absolute_tolerance" valueReference="188" description="absolute tolerance per state of the adaptive method, a number applied in each state's SI unit (m, rad, m/s, rad/s): unit 1 because one value serves states of four units" causality="parameter" variability="tunable">
      <Real unit="1" min="1e-15" max="0.1" start="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="integrator.max_step" valueReference="189" description="largest step of the adaptive method" causality="parameter" variability="tunable">
      <Real unit="s" min="1e-12" max="1.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="integrator.min_step" valueReference="190" description="smallest step of the adaptive method before a step is discarded" causality="parameter" variability="tunable">
      <Real unit="s" min="1e-12" max="1.0" start="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="integrator.method" valueReference="204" description="time integration method inside each communication step" causality="parameter" variability="tunable">
      <Enumeration declaredType="IntegratorMethod" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="integrator.method_number" valueReference="218" description="time integration method inside each communication step as the Integer item value of IntegratorMethod (integrator.method); the same parameter as integrator.method: setting either sets both (for importers that skip Enumeration variables, e.g. libcosim)" causality="parameter" variability="tunable">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance.wheelset_lateral_displacement" valueReference="191" description="lateral displacement added to every wheelset at the start" causality="parameter" variability="fixed">
      <Real unit="m" min="-0.01" max="0.01" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance.wheelset_lateral_velocity" valueReference="192" description="lateral velocity added to every wheelset at the start" causality="parameter" variability="fixed">
      <Real unit="m/s" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance.wheelset_yaw_angle" valueReference="193" description="yaw angle added to every wheelset at the start" causality="parameter" variability="fixed">
      <Real unit="rad" min="-0.01" max="0.01" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.length" valueReference="194" description="length of the synthetic irregularity" causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" max="200000.0" start="3000.0"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.spacing" valueReference="195" description="spacing of the synthetic samples" causality="parameter" variability="fixed">
      <Real unit="m" min="0.05" max="0.5" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.shortest_wavelength" valueReference="196" description="shortest wavelength of the synthetic irregularity" causality="parameter" variability="fixed">
      <Real unit="m" min="0.5" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.longest_wavelength" valueReference="197" description="longest wavelength of the synthetic irregularity" causality="parameter" variability="fixed">
      <Real unit="m" min="0.5" max="1000.0" start="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.fade_in" valueReference="198" description="length over which the irregularity fades in from the design track" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="10000.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.spectrum" valueReference="211" description="the rails' own irregularity, synthetic from a named spectrum (german-low, german-high, fra-4, fra-5, fra-6) with irregularity.seed; empty: none (the design track, to which the track inputs add); excludes irregularity.file" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.file" valueReference="212" description="the rails' own irregularity from a measured file (CSV, docs/irregularities.md), relative to the resources directory or absolute; empty: none; excludes irregularity.spectrum" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.seed" valueReference="275" description="seed of the synthetic irregularity (irregularity.spectrum): the same seed gives the same track on any machine" causality="parameter" variability="fixed">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="start_from_quasi_static" valueReference="206" description="start from the quasi-static curving state at the initial vehicle.v and wind.v (Newton's method); false: from the centred state. The disturbance is added in both cases" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="61" dependencies="1 201 202 203 204 208 209 210 211"/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="77" dependencies="1 215 216 217 218 222 223 224 225"/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="93" dependencies="1 229 230 231 232 236 237 238 239"/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="109" dependencies="1 243 244 245 246 250 251 252 253"/>
      <Unknown index="205" dependencies="1 201 202 203 204 208 209 210 211"/>
      <Unknown index="206" dependencies="1 201 202 203 204 208 209 210 211"/>
      <Unknown index="207" dependencies="1 201 202 203 204 208 209 210 211"/>
      <Unknown index="212" dependencies="1 201 202 203 204 208 209 210 211"/>
      <Unknown index="213" dependencies="1 201 202 203 204 208 209 210 211"/>
      <Unknown index="214" dependencies="1 201 202 203 204 208 209 210 211"/>
      <Unknown index="219" dependencies="1 215 216 217 218 222 223 224 225"/>
      <Unknown index="220" dependencies="1 215 216 217 218 222 223 224 225"/>
      <Unknown index="221" dependencies="1 215 216 217 218 222 223 224 225"/>
      <Unknown index="226" dependencies="1 215 216 217 218 222 223 224 225"/>
      <Unknown index="227" dependencies="1 215 216 217 218 222 223 224 225"/>
      <Unknown index="228" dependencies="1 215 216 217 218 222 223 224 225"/>
      <Unknown index="233" dependencies="1 229 230 231 232 236 237 238 239"/>
      <Unknown index="234" dependencies="1 229 230 231 232 236 237 238 239"/>
      <Unknown index="235" dependencies="1 229 230 231 232 236 237 238 239"/>
      <Unknown index="240" dependencies="1 229 230 231 232 236 237 238 239"/>
      <Unknown index="241" dependencies="1 229 230 231 232 236 237 238 239"/>
      <Unknown index="242" dependencies="1 229 230 231 232 236 237 238 239"/>
      <Unknown index="247" dependencies="1 243 244 245 246 250 251 252 253"/>
      <Unknown index="248" dependencies="1 243 244 245 246 250 251 252 253"/>
      <Unknown index="249" dependencies="1 243 244 245 246 250 251 252 253"/>
      <Unknown index="254" dependencies="1 243 244 245 246 250 251 252 253"/>
      <Unknown index="255" dependencies="1 243 244 245 246 250 251 252 253"/>
      <Unknown index="256" dependencies="1 243 244 245 246 250 251 252 253"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="61"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="77"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="93"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="109"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
