// Covers: identifiers that begin with a keyword or contain one, which must stay identifiers
// (keywords end at a word boundary): endTime, inlet, initialValue, flowRate, derivative,
// orifice, android, notch, iff, thenValue, elsewhere, whenever, loopGain, returnLine,
// breakPressure, streamline, classic, modelled, equationCount, algorithmic, external_,
// eachValue, finalValue, innerRadius, outerRadius, typeCode, importance, extendsLength,
// withinLimit, trueValue, falseAlarm, constantFlow, discreteState, parameterSet,
// inputSignal, outputSignal, connectorCount, protectedFlag, publicFlag, pureWater,
// impureSource, partialSum, recordCount, blockSize, functional, operatorGain, packageName,
// encapsulatedFlag, expandableBus, enumerationSize, redeclared, replaceableValve,
// constrainedbyX, annotationText, forceValue, whileCount, end_, _end.
model KeywordPrefixes "Names that start like keywords"
  parameter Real endTime = 1, initialValue = 0, flowRate = 1e-4, derivative = 0;
  parameter Real orifice = 1, android = 2, notch = 3, iff = 4, thenValue = 5, elsewhere = 6;
  parameter Real whenever = 7, loopGain = 8, returnLine = 9, breakPressure = 10;
  parameter Real streamline = 11, classic = 12, modelled = 13, equationCount = 14;
  parameter Real algorithmic = 15, external_ = 16, eachValue = 17, finalValue = 18;
  parameter Real innerRadius = 19, outerRadius = 20, typeCode = 21, importance = 22;
  parameter Real extendsLength = 23, withinLimit = 24;
  parameter Boolean trueValue = true, falseAlarm = false;
  parameter Real constantFlow = 25, discreteState = 26, parameterSet = 27;
  parameter Real connectorCount = 28, protectedFlag = 29, publicFlag = 30, pureWater = 31;
  parameter Real impureSource = 32, partialSum = 33, recordCount = 34, blockSize = 35;
  parameter Real functional = 36, operatorGain = 37, packageName = 38, encapsulatedFlag = 39;
  parameter Real expandableBus = 40, enumerationSize = 41, redeclared = 42;
  parameter Real replaceableValve = 43, constrainedbyX = 44, annotationText = 45;
  parameter Real forceValue = 46, whileCount = 47, end_ = 48, _end = 49;
  input Real inputSignal;
  output Real outputSignal;
  Real inlet;
equation
  inlet = if trueValue and not falseAlarm then flowRate*endTime else initialValue;
  outputSignal = inputSignal*loopGain + orifice - notch*iff + end_*_end;
end KeywordPrefixes;
