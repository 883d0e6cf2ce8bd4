<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="CombinedSlipTireNative3 (C, FMI 3.0)" instantiationToken="{de677d34-eae7-54a4-b89d-2460d0b004a5}" description="Gäfvert–Svendenius semi-empirical combined-slip tire model (Lund 2003, ISRN LUTFD2/TFRT--7606--SE): Fx, Fy and Mz from pure-slip Magic Formula curves through the brush model. Report axes (x forward, y right, z down; lambda &gt; 0 braking) unless parameter axes = iso (ISO 8855 / TYDEX)." version="0.1.0" license="BSD-3-Clause" generationTool="combined-slip 0.1.0 build_fmu.py" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="CombinedSlipTireNative3" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="CombinedSlipTireNative3" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Slip" unit="1" quantity="Slip"/>
    <Float64Type name="Ratio" unit="1" quantity="Ratio"/>
    <Float64Type name="Angle" unit="rad" quantity="Angle" displayUnit="deg"/>
    <Float64Type name="Velocity" unit="m/s" quantity="Velocity"/>
    <Float64Type name="Force" unit="N" quantity="Force"/>
    <Float64Type name="Torque" unit="N.m" quantity="Torque"/>
    <Float64Type name="Length" unit="m" quantity="Length"/>
    <Float64Type name="Coefficient" unit="1"/>
    <Float64Type name="SlipRate" unit="1/s" quantity="SlipRate"/>
    <Float64Type name="AngularVelocity" unit="rad/s" quantity="AngularVelocity" displayUnit="deg/s"/>
    <Float64Type name="Time" unit="s" quantity="Time"/>
    <EnumerationType name="AdhesionModel">
      <Item name="deformation" value="1" description="deformation-invariant pure slips, Property 5"/>
      <Item name="region" value="2" description="region-invariant pure slips, Property 8"/>
    </EnumerationType>
    <EnumerationType name="SlidingModel">
      <Item name="deformation" value="1" description="deformation-invariant pure slips, Property 6 (projection friction only)"/>
      <Item name="region" value="2" description="region-invariant pure slips, Property 9"/>
      <Item name="velocity" value="3" description="slip-velocity-invariant pure slips, Property 11"/>
      <Item name="velocity_component" value="4" description="slip-velocity-component-invariant pure slips, Property 13 (projection friction only)"/>
    </EnumerationType>
    <EnumerationType name="FrictionModel">
      <Item name="collinear" value="1" description="sliding force opposite to the slip velocity, (41)"/>
      <Item name="projection" value="2" description="slip projection, (47)"/>
      <Item name="mdr" value="3" description="maximum dissipation rate, (44)"/>
    </EnumerationType>
    <EnumerationType name="DrivingCorrection">
      <Item name="auto" value="1" description="on for a pure-slip source valid for braking only, off for one with driving data"/>
      <Item name="on" value="2" description="driving side from the braking curve, (108)-(109)"/>
      <Item name="off" value="3" description="driving side from the curve as it is"/>
    </EnumerationType>
    <EnumerationType name="CombinationModel">
      <Item name="semi_empirical" value="1" description="the report's semi-empirical model, Sections 3 and 4"/>
      <Item name="friction_ellipse" value="2" description="the friction ellipse (13)-(14) on the same pure-slip curves, for comparison; it has no aligning moment or force parts, which are output as 0"/>
    </EnumerationType>
    <EnumerationType name="Axes">
      <Item name="report" value="1" description="the report's (SAE J670e): x forward, y right, z down; lambda &gt; 0 braking"/>
      <Item name="iso" value="2" description="ISO 8855 / TYDEX: x forward, y left, z up; the lambda input is kappa = -lambda (&gt; 0 driving), alpha, Fy and Mz change sign"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Saturated inputs and other fmi2Warning messages"/>
    <Category name="logStatusDiscard" description="Rejected Model Exchange evaluations and status queries without an answer (Discard)"/>
    <Category name="logStatusError" description="Rejected steps, invalid inputs, parameters, states and calls (fmi2Error)"/>
    <Category name="logStatusFatal" description="Unrecoverable failures (fmi2Fatal)"/>
    <Category name="logAll" description="All messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="52" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="lambda" valueReference="0" description="Longitudinal slip (vx - Omega*Re)/vx, &gt; 0 braking, 1 locked wheel (axes = iso: kappa = -lambda); saturated to [-1, 1]" causality="input" variability="continuous" declaredType="Slip" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="alpha" valueReference="1" description="Slip angle, tan(alpha) = vy/vx, &gt; 0 when the wheel moves to its right (axes = iso: to its left); saturated to [-pi/2, pi/2]" causality="input" variability="continuous" declaredType="Angle" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    <Float64 name="v" valueReference="2" description="Wheel-centre speed, &gt;= 0; negative values are saturated to 0" causality="input" variability="continuous" declaredType="Velocity" min="0.0" start="0.0"/>
    <Float64 name="Fz" valueReference="3" description="Normal load; Fz &lt;= 0 is a wheel off the ground and gives zero forces" causality="input" variability="continuous" declaredType="Force" min="0.0" start="0.0"/>
    <Float64 name="Fx" valueReference="4" description="Longitudinal force, opposite in sign to lambda" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="Fy" valueReference="5" description="Lateral force, opposite in sign to alpha" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="Mz" valueReference="6" description="Aligning moment Mz' + Mz'', with the sign of alpha at small slip" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="Fx_adhesion" valueReference="7" description="Adhesive part of Fx, Property 5 or 8" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="Fx_sliding" valueReference="8" description="Sliding part of Fx, Property 6, 9, 11 or 13" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="Fy_adhesion" valueReference="9" description="Adhesive part of Fy, Property 5 or 8" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="Fy_sliding" valueReference="10" description="Sliding part of Fy, Property 6, 9, 11 or 13" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="Mz_lateral" valueReference="11" description="Mz' from the lateral force distribution, Property 14" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="Mz_deformation" valueReference="12" description="Mz'' from the tread deformation, (61)-(62)" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="psi" valueReference="13" description="Normalised slip psi (33), saturated at 1 (full sliding)" causality="output" variability="continuous" initial="calculated" declaredType="Ratio"/>
    <Float64 name="rho_x" valueReference="14" description="Ratio of adhesive to sliding friction, longitudinal, &gt; 0 (Section 4.1)" causality="parameter" variability="tunable" declaredType="Ratio" min="0.0" start="1.0"/>
    <Float64 name="rho_y" valueReference="15" description="Ratio of adhesive to sliding friction, lateral, &gt; 0 (Section 4.1)" causality="parameter" variability="tunable" declaredType="Ratio" min="0.0" start="1.0"/>
    <Float64 name="Bx" valueReference="16" description="Magic Formula stiffness factor B of x (12), &gt; 0" causality="parameter" variability="tunable" declaredType="Coefficient" min="0.0" start="10.0"/>
    <Float64 name="Cx" valueReference="17" description="Magic Formula shape factor C of x (12), &gt; 0" causality="parameter" variability="tunable" declaredType="Coefficient" min="0.0" start="1.9"/>
    <Float64 name="Dx" valueReference="18" description="Magic Formula peak factor D of x per unit load (friction coefficient), &gt; 0" causality="parameter" variability="tunable" declaredType="Coefficient" min="0.0" start="1.0"/>
    <Float64 name="Ex" valueReference="19" description="Magic Formula curvature factor E of x (12), &lt;= 1" causality="parameter" variability="tunable" declaredType="Coefficient" max="1.0" start="0.97"/>
    <Float64 name="By" valueReference="20" description="Magic Formula stiffness factor B of y (12), &gt; 0" causality="parameter" variability="tunable" declaredType="Coefficient" min="0.0" start="11.0"/>
    <Float64 name="Cy" valueReference="21" description="Magic Formula shape factor C of y (12), &gt; 0" causality="parameter" variability="tunable" declaredType="Coefficient" min="0.0" start="1.3"/>
    <Float64 name="Dy" valueReference="22" description="Magic Formula peak factor D of y per unit load (friction coefficient), &gt; 0" causality="parameter" variability="tunable" declaredType="Coefficient" min="0.0" start="0.95"/>
    <Float64 name="Ey" valueReference="23" description="Magic Formula curvature factor E of y (12), &lt;= 1" causality="parameter" variability="tunable" declaredType="Coefficient" max="1.0" start="-1.0"/>
    <Float64 name="Bz" valueReference="24" description="Magic Formula stiffness factor B of z (12), &gt; 0" causality="parameter" variability="tunable" declaredType="Coefficient" min="0.0" start="8.0"/>
    <Float64 name="Cz" valueReference="25" description="Magic Formula shape factor C of z (12), &gt; 0" causality="parameter" variability="tunable" declaredType="Coefficient" min="0.0" start="2.3"/>
    <Float64 name="Dz" valueReference="26" description="Magic Formula peak factor D of z per unit load (length, Mz/Fz), &gt; 0" causality="parameter" variability="tunable" declaredType="Length" min="0.0" start="0.015"/>
    <Float64 name="Ez" valueReference="27" description="Magic Formula curvature factor E of z (12), &lt;= 1" causality="parameter" variability="tunable" declaredType="Coefficient" max="1.0" start="-2.0"/>
    <Float64 name="v0" valueReference="28" description="Speed at which the pure-slip curves hold (Section 5.3); 0 takes the tir_file's LONGVL, or 10 m/s for the constant coefficients" causality="parameter" variability="tunable" declaredType="Velocity" min="0.0" start="0.0"/>
    <Float64 name="limit_slip_x" valueReference="29" description="Longitudinal limit slip sigma_x0; 0 derives it by (94a)" causality="parameter" variability="tunable" declaredType="Slip" min="0.0" start="0.0"/>
    <Float64 name="limit_slip_y" valueReference="30" description="Lateral limit slip sigma_y0; 0 derives it by (94b), or (105) with carcass_compensation" causality="parameter" variability="tunable" declaredType="Slip" min="0.0" start="0.0"/>
    <Float64 name="relaxation_length_x" valueReference="31" description="Longitudinal relaxation length of the slip lag (11); 0 is steady state" causality="parameter" variability="tunable" declaredType="Length" min="0.0" start="0.0"/>
    <Float64 name="relaxation_length_y" valueReference="32" description="Lateral relaxation length of the slip lag (11); 0 is steady state" causality="parameter" variability="tunable" declaredType="Length" min="0.0" start="0.0"/>
    <Enumeration name="adhesion" valueReference="33" description="Equivalent pure slip of the adhesion forces" causality="parameter" variability="fixed" declaredType="AdhesionModel" start="1"/>
    <Enumeration name="sliding" valueReference="34" description="Equivalent pure slip of the sliding forces" causality="parameter" variability="fixed" declaredType="SlidingModel" start="3"/>
    <Enumeration name="friction" valueReference="35" description="Sliding-friction direction (48)-(50)" causality="parameter" variability="fixed" declaredType="FrictionModel" start="1"/>
    <Enumeration name="driving_correction" valueReference="36" description="Build the driving side from the braking curve, Section 4.4: auto applies it to the constant coefficients (valid for braking only) and not to a tir_file (its own driving data)" causality="parameter" variability="fixed" declaredType="DrivingCorrection" start="1"/>
    <Boolean name="carcass_compensation" valueReference="37" description="Flexible-carcass limit slip (105) instead of (94b)" causality="parameter" variability="fixed" start="false"/>
    <String name="tir_file" valueReference="38" description="Pure-slip curves from this .tir file (MF 5.2/PAC2002 or MF 6.1) instead of the constant Magic Formula coefficients, which are then ignored; a relative name resolves in the FMU's resources, an absolute path or file:// URI is used as given; empty uses the coefficients" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Enumeration name="combination" valueReference="39" description="How the pure-slip curves combine: the report's model or the friction ellipse" causality="parameter" variability="fixed" declaredType="CombinationModel" start="1"/>
    <Int32 name="adhesion_code" valueReference="40" description="Integer mirror of adhesion for importers that ignore Enumerations (libcosim): 0 follows adhesion, another value of AdhesionModel overrides it" causality="parameter" variability="fixed" min="0" max="2" start="0"/>
    <Int32 name="sliding_code" valueReference="41" description="Integer mirror of sliding for importers that ignore Enumerations (libcosim): 0 follows sliding, another value of SlidingModel overrides it" causality="parameter" variability="fixed" min="0" max="4" start="0"/>
    <Int32 name="friction_code" valueReference="42" description="Integer mirror of friction for importers that ignore Enumerations (libcosim): 0 follows friction, another value of FrictionModel overrides it" causality="parameter" variability="fixed" min="0" max="3" start="0"/>
    <Int32 name="driving_correction_code" valueReference="43" description="Integer mirror of driving_correction for importers that ignore Enumerations (libcosim): 0 follows driving_correction, another value of DrivingCorrection overrides it" causality="parameter" variability="fixed" min="0" max="3" start="0"/>
    <Int32 name="combination_code" valueReference="44" description="Integer mirror of combination for importers that ignore Enumerations (libcosim): 0 follows combination, another value of CombinationModel overrides it" causality="parameter" variability="fixed" min="0" max="2" start="0"/>
    <Int32 name="tir_resource" valueReference="45" description="A shipped .tir file by number, for importers that cannot set Strings (fmpy's SSP master): 0 none, 1 PacejkaBook_Defaults_mf61.tir, 2 mf_185_80R14.tir, 3 sedan_245_40R18_pac2002.tir, 4 truck_335_65R22_5_G275MSA_95psi.tir; setting both tir_resource and tir_file is an error" causality="parameter" variability="fixed" min="0" max="4" start="0"/>
    <Enumeration name="axes" valueReference="46" description="Axes of the slip inputs and of the outputs; iso reads lambda as kappa" causality="parameter" variability="fixed" declaredType="Axes" start="1"/>
    <Int32 name="axes_code" valueReference="47" description="Integer mirror of axes for importers that ignore Enumerations (libcosim): 0 follows axes, another value of Axes overrides it" causality="parameter" variability="fixed" min="0" max="2" start="0"/>
    <Float64 name="lambda_relaxed" valueReference="48" description="Lagged longitudinal slip lambda' of the relaxation (11), the slip the model sees when relaxation_length_x &gt; 0; started at lambda when initialisation ends" causality="local" variability="continuous" initial="calculated" declaredType="Slip"/>
    <Float64 name="alpha_relaxed" valueReference="49" description="Lagged slip angle alpha' of the relaxation (11), the angle the model sees when relaxation_length_y &gt; 0; started at alpha when initialisation ends" causality="local" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="der(lambda_relaxed)" valueReference="50" description="v (lambda - lambda')/relaxation_length_x by (11); 0 when relaxation_length_x = 0" causality="local" variability="continuous" initial="calculated" declaredType="SlipRate" derivative="48"/>
    <Float64 name="der(alpha_relaxed)" valueReference="51" description="v (alpha - alpha')/relaxation_length_y by (11); 0 when relaxation_length_y = 0" causality="local" variability="continuous" initial="calculated" declaredType="AngularVelocity" derivative="49"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4" dependencies="0 1 2 3 48 49"/>
    <Output valueReference="5" dependencies="0 1 2 3 48 49"/>
    <Output valueReference="6" dependencies="0 1 2 3 48 49"/>
    <Output valueReference="7" dependencies="0 1 2 3 48 49"/>
    <Output valueReference="8" dependencies="0 1 2 3 48 49"/>
    <Output valueReference="9" dependencies="0 1 2 3 48 49"/>
    <Output valueReference="10" dependencies="0 1 2 3 48 49"/>
    <Output valueReference="11" dependencies="0 1 2 3 48 49"/>
    <Output valueReference="12" dependencies="0 1 2 3 48 49"/>
    <Output valueReference="13" dependencies="0 1 2 3 48 49"/>
    <ContinuousStateDerivative valueReference="50" dependencies="0 2 48"/>
    <ContinuousStateDerivative valueReference="51" dependencies="1 2 49"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
  </ModelStructure>
</fmiModelDescription>
