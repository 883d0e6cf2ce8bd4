<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CombinedSlipTire (Python, pythonfmu)" guid="{5aba417a-b5af-5312-8827-7d34348370d7}" description="Gäfvert–Svendenius semi-empirical combined-slip tire model (Lund 2003, ISRN LUTFD2/TFRT--7606--SE): Fx, Fy and Mz from pure-slip Magic Formula curves through the brush model. Report axes (x forward, y right, z down; lambda &gt; 0 braking) unless parameter axes = iso (ISO 8855 / TYDEX)." version="0.1.0" license="BSD-3-Clause" generationTool="combined-slip 0.1.0 build_fmu.py with pythonfmu 0.7.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="CombinedSlipTire" needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Slip">
      <Real unit="1" quantity="Slip"/>
    </SimpleType>
    <SimpleType name="Ratio">
      <Real unit="1" quantity="Ratio"/>
    </SimpleType>
    <SimpleType name="Angle">
      <Real unit="rad" quantity="Angle" displayUnit="deg"/>
    </SimpleType>
    <SimpleType name="Velocity">
      <Real unit="m/s" quantity="Velocity"/>
    </SimpleType>
    <SimpleType name="Force">
      <Real unit="N" quantity="Force"/>
    </SimpleType>
    <SimpleType name="Torque">
      <Real unit="N.m" quantity="Torque"/>
    </SimpleType>
    <SimpleType name="Length">
      <Real unit="m" quantity="Length"/>
    </SimpleType>
    <SimpleType name="Coefficient">
      <Real unit="1"/>
    </SimpleType>
    <SimpleType name="AdhesionModel">
      <Enumeration>
        <Item name="deformation" value="1" description="deformation-invariant pure slips, Property 5"/>
        <Item name="region" value="2" description="region-invariant pure slips, Property 8"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SlidingModel">
      <Enumeration>
        <Item name="deformation" value="1" description="deformation-invariant pure slips, Property 6 (projection friction only)"/>
        <Item name="region" value="2" description="region-invariant pure slips, Property 9"/>
        <Item name="velocity" value="3" description="slip-velocity-invariant pure slips, Property 11"/>
        <Item name="velocity_component" value="4" description="slip-velocity-component-invariant pure slips, Property 13 (projection friction only)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="FrictionModel">
      <Enumeration>
        <Item name="collinear" value="1" description="sliding force opposite to the slip velocity, (41)"/>
        <Item name="projection" value="2" description="slip projection, (47)"/>
        <Item name="mdr" value="3" description="maximum dissipation rate, (44)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="DrivingCorrection">
      <Enumeration>
        <Item name="auto" value="1" description="on for a pure-slip source valid for braking only, off for one with driving data"/>
        <Item name="on" value="2" description="driving side from the braking curve, (108)-(109)"/>
        <Item name="off" value="3" description="driving side from the curve as it is"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="CombinationModel">
      <Enumeration>
        <Item name="semi_empirical" value="1" description="the report's semi-empirical model, Sections 3 and 4"/>
        <Item name="friction_ellipse" value="2" description="the friction ellipse (13)-(14) on the same pure-slip curves, for comparison; it has no aligning moment or force parts, which are output as 0"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Axes">
      <Enumeration>
        <Item name="report" value="1" description="the report's (SAE J670e): x forward, y right, z down; lambda &gt; 0 braking"/>
        <Item name="iso" value="2" description="ISO 8855 / TYDEX: x forward, y left, z up; the lambda input is kappa = -lambda (&gt; 0 driving), alpha, Fy and Mz change sign"/>
      </Enumeration>
    </SimpleType>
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
    <ScalarVariable name="lambda" valueReference="0" description="Longitudinal slip (vx - Omega*Re)/vx, &gt; 0 braking, 1 locked wheel (axes = iso: kappa = -lambda); saturated to [-1, 1]" causality="input" variability="continuous">
      <Real declaredType="Slip" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha" valueReference="1" description="Slip angle, tan(alpha) = vy/vx, &gt; 0 when the wheel moves to its right (axes = iso: to its left); saturated to [-pi/2, pi/2]" causality="input" variability="continuous">
      <Real declaredType="Angle" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="2" description="Wheel-centre speed, &gt;= 0; negative values are saturated to 0" causality="input" variability="continuous">
      <Real declaredType="Velocity" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fz" valueReference="3" description="Normal load; Fz &lt;= 0 is a wheel off the ground and gives zero forces" causality="input" variability="continuous">
      <Real declaredType="Force" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fx" valueReference="4" description="Longitudinal force, opposite in sign to lambda" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="Fy" valueReference="5" description="Lateral force, opposite in sign to alpha" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="Mz" valueReference="6" description="Aligning moment Mz' + Mz'', with the sign of alpha at small slip" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <ScalarVariable name="Fx_adhesion" valueReference="7" description="Adhesive part of Fx, Property 5 or 8" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="Fx_sliding" valueReference="8" description="Sliding part of Fx, Property 6, 9, 11 or 13" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="Fy_adhesion" valueReference="9" description="Adhesive part of Fy, Property 5 or 8" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="Fy_sliding" valueReference="10" description="Sliding part of Fy, Property 6, 9, 11 or 13" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="Mz_lateral" valueReference="11" description="Mz' from the lateral force distribution, Property 14" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <ScalarVariable name="Mz_deformation" valueReference="12" description="Mz'' from the tread deformation, (61)-(62)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="13" description="Normalised slip psi (33), saturated at 1 (full sliding)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio"/>
    </ScalarVariable>
    <ScalarVariable name="rho_x" valueReference="14" description="Ratio of adhesive to sliding friction, longitudinal, &gt; 0 (Section 4.1)" causality="parameter" variability="tunable">
      <Real declaredType="Ratio" min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rho_y" valueReference="15" description="Ratio of adhesive to sliding friction, lateral, &gt; 0 (Section 4.1)" causality="parameter" variability="tunable">
      <Real declaredType="Ratio" min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bx" valueReference="16" description="Magic Formula stiffness factor B of x (12), &gt; 0" causality="parameter" variability="tunable">
      <Real declaredType="Coefficient" min="0.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Cx" valueReference="17" description="Magic Formula shape factor C of x (12), &gt; 0" causality="parameter" variability="tunable">
      <Real declaredType="Coefficient" min="0.0" start="1.9"/>
    </ScalarVariable>
    <ScalarVariable name="Dx" valueReference="18" description="Magic Formula peak factor D of x per unit load (friction coefficient), &gt; 0" causality="parameter" variability="tunable">
      <Real declaredType="Coefficient" min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ex" valueReference="19" description="Magic Formula curvature factor E of x (12), &lt;= 1" causality="parameter" variability="tunable">
      <Real declaredType="Coefficient" max="1.0" start="0.97"/>
    </ScalarVariable>
    <ScalarVariable name="By" valueReference="20" description="Magic Formula stiffness factor B of y (12), &gt; 0" causality="parameter" variability="tunable">
      <Real declaredType="Coefficient" min="0.0" start="11.0"/>
    </ScalarVariable>
    <ScalarVariable name="Cy" valueReference="21" description="Magic Formula shape factor C of y (12), &gt; 0" causality="parameter" variability="tunable">
      <Real declaredType="Coefficient" min="0.0" start="1.3"/>
    </ScalarVariable>
    <ScalarVariable name="Dy" valueReference="22" description="Magic Formula peak factor D of y per unit load (friction coefficient), &gt; 0" causality="parameter" variability="tunable">
      <Real declaredType="Coefficient" min="0.0" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="Ey" valueReference="23" description="Magic Formula curvature factor E of y (12), &lt;= 1" causality="parameter" variability="tunable">
      <Real declaredType="Coefficient" max="1.0" start="-1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bz" valueReference="24" description="Magic Formula stiffness factor B of z (12), &gt; 0" causality="parameter" variability="tunable">
      <Real declaredType="Coefficient" min="0.0" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="Cz" valueReference="25" description="Magic Formula shape factor C of z (12), &gt; 0" causality="parameter" variability="tunable">
      <Real declaredType="Coefficient" min="0.0" start="2.3"/>
    </ScalarVariable>
    <ScalarVariable name="Dz" valueReference="26" description="Magic Formula peak factor D of z per unit load (length, Mz/Fz), &gt; 0" causality="parameter" variability="tunable">
      <Real declaredType="Length" min="0.0" start="0.015"/>
    </ScalarVariable>
    <ScalarVariable name="Ez" valueReference="27" description="Magic Formula curvature factor E of z (12), &lt;= 1" causality="parameter" variability="tunable">
      <Real declaredType="Coefficient" max="1.0" start="-2.0"/>
    </ScalarVariable>
    <ScalarVariable name="v0" valueReference="28" description="Speed at which the pure-slip curves hold (Section 5.3); 0 takes the tir_file's LONGVL, or 10 m/s for the constant coefficients" causality="parameter" variability="tunable">
      <Real declaredType="Velocity" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="limit_slip_x" valueReference="29" description="Longitudinal limit slip sigma_x0; 0 derives it by (94a)" causality="parameter" variability="tunable">
      <Real declaredType="Slip" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="limit_slip_y" valueReference="30" description="Lateral limit slip sigma_y0; 0 derives it by (94b), or (105) with carcass_compensation" causality="parameter" variability="tunable">
      <Real declaredType="Slip" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="relaxation_length_x" valueReference="31" description="Longitudinal relaxation length of the slip lag (11); 0 is steady state" causality="parameter" variability="tunable">
      <Real declaredType="Length" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="relaxation_length_y" valueReference="32" description="Lateral relaxation length of the slip lag (11); 0 is steady state" causality="parameter" variability="tunable">
      <Real declaredType="Length" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="adhesion" valueReference="33" description="Equivalent pure slip of the adhesion forces" causality="parameter" variability="fixed">
      <Enumeration declaredType="AdhesionModel" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="sliding" valueReference="34" description="Equivalent pure slip of the sliding forces" causality="parameter" variability="fixed">
      <Enumeration declaredType="SlidingModel" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="friction" valueReference="35" description="Sliding-friction direction (48)-(50)" causality="parameter" variability="fixed">
      <Enumeration declaredType="FrictionModel" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="driving_correction" valueReference="36" description="Build the driving side from the braking curve, Section 4.4: auto applies it to the constant coefficients (valid for braking only) and not to a tir_file (its own driving data)" causality="parameter" variability="fixed">
      <Enumeration declaredType="DrivingCorrection" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="carcass_compensation" valueReference="37" description="Flexible-carcass limit slip (105) instead of (94b)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="tir_file" valueReference="38" description="Pure-slip curves from this .tir file (MF 5.2/PAC2002 or MF 6.1) instead of the constant Magic Formula coefficients, which are then ignored; a relative name resolves in the FMU's resources, an absolute path or file:// URI is used as given; empty uses the coefficients" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="combination" valueReference="39" description="How the pure-slip curves combine: the report's model or the friction ellipse" causality="parameter" variability="fixed">
      <Enumeration declaredType="CombinationModel" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="adhesion_code" valueReference="40" description="Integer mirror of adhesion for importers that ignore Enumerations (libcosim): 0 follows adhesion, another value of AdhesionModel overrides it" causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sliding_code" valueReference="41" description="Integer mirror of sliding for importers that ignore Enumerations (libcosim): 0 follows sliding, another value of SlidingModel overrides it" causality="parameter" variability="fixed">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction_code" valueReference="42" description="Integer mirror of friction for importers that ignore Enumerations (libcosim): 0 follows friction, another value of FrictionModel overrides it" causality="parameter" variability="fixed">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="driving_correction_code" valueReference="43" description="Integer mirror of driving_correction for importers that ignore Enumerations (libcosim): 0 follows driving_correction, another value of DrivingCorrection overrides it" causality="parameter" variability="fixed">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="combination_code" valueReference="44" description="Integer mirror of combination for importers that ignore Enumerations (libcosim): 0 follows combination, another value of CombinationModel overrides it" causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tir_resource" valueReference="45" description="A shipped .tir file by number, for importers that cannot set Strings (fmpy's SSP master): 0 none, 1 PacejkaBook_Defaults_mf61.tir, 2 mf_185_80R14.tir, 3 sedan_245_40R18_pac2002.tir, 4 truck_335_65R22_5_G275MSA_95psi.tir; setting both tir_resource and tir_file is an error" causality="parameter" variability="fixed">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="axes" valueReference="46" description="Axes of the slip inputs and of the outputs; iso reads lambda as kappa" causality="parameter" variability="fixed">
      <Enumeration declaredType="Axes" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="axes_code" valueReference="47" description="Integer mirror of axes for importers that ignore Enumerations (libcosim): 0 follows axes, another value of Axes overrides it" causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
