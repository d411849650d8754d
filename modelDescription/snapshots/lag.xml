<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Tern first-order lag" guid="{1c5f5eea-6315-3739-6147-2c68baf743f8}" description="First-order lag y' = (u - y)/tau on 8 channels, exactly integrated: actuator or sensor dynamics between two FMUs." author="Tern" version="0.1.0" license="MIT OR Apache-2.0" generationTool="Tern fmu-export 0.1.0" generationDateAndTime="2026-12-13T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="lag" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, parameter checks and internal events"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="tau" valueReference="0" description="Time constant of every channel's lag y' = (u - y)/tau (the -3 dB bandwidth is 1/(2 pi tau))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="y0[1]" valueReference="1" description="Output of channel 1 at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y0[2]" valueReference="2" description="Output of channel 2 at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y0[3]" valueReference="3" description="Output of channel 3 at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y0[4]" valueReference="4" description="Output of channel 4 at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y0[5]" valueReference="5" description="Output of channel 5 at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y0[6]" valueReference="6" description="Output of channel 6 at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y0[7]" valueReference="7" description="Output of channel 7 at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y0[8]" valueReference="8" description="Output of channel 8 at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u[1]" valueReference="100" description="Input of channel 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u[2]" valueReference="101" description="Input of channel 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u[3]" valueReference="102" description="Input of channel 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u[4]" valueReference="103" description="Input of channel 4" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u[5]" valueReference="104" description="Input of channel 5" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u[6]" valueReference="105" description="Input of channel 6" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u[7]" valueReference="106" description="Input of channel 7" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u[8]" valueReference="107" description="Input of channel 8" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[1]" valueReference="200" description="Output of channel 1: the lagged input (a state, no feedthrough)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[2]" valueReference="201" description="Output of channel 2: the lagged input (a state, no feedthrough)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[3]" valueReference="202" description="Output of channel 3: the lagged input (a state, no feedthrough)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[4]" valueReference="203" description="Output of channel 4: the lagged input (a state, no feedthrough)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[5]" valueReference="204" description="Output of channel 5: the lagged input (a state, no feedthrough)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[6]" valueReference="205" description="Output of channel 6: the lagged input (a state, no feedthrough)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[7]" valueReference="206" description="Output of channel 7: the lagged input (a state, no feedthrough)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[8]" valueReference="207" description="Output of channel 8: the lagged input (a state, no feedthrough)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y_dot[1]" valueReference="208" description="Rate (u - y)/tau of channel 1 (the unit of u per second)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y_dot[2]" valueReference="209" description="Rate (u - y)/tau of channel 2 (the unit of u per second)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y_dot[3]" valueReference="210" description="Rate (u - y)/tau of channel 3 (the unit of u per second)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y_dot[4]" valueReference="211" description="Rate (u - y)/tau of channel 4 (the unit of u per second)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y_dot[5]" valueReference="212" description="Rate (u - y)/tau of channel 5 (the unit of u per second)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y_dot[6]" valueReference="213" description="Rate (u - y)/tau of channel 6 (the unit of u per second)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y_dot[7]" valueReference="214" description="Rate (u - y)/tau of channel 7 (the unit of u per second)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y_dot[8]" valueReference="215" description="Rate (u - y)/tau of channel 8 (the unit of u per second)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="max_substeps" valueReference="0" description="Most internal substeps one fmi2DoStep may take (each no longer than the model's maximum internal step): a longer step is refused with fmi2Error, so that the work of one call is bounded; raise it for long communication steps" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="100000"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies="10"/>
      <Unknown index="27" dependencies="11"/>
      <Unknown index="28" dependencies="12"/>
      <Unknown index="29" dependencies="13"/>
      <Unknown index="30" dependencies="14"/>
      <Unknown index="31" dependencies="15"/>
      <Unknown index="32" dependencies="16"/>
      <Unknown index="33" dependencies="17"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
