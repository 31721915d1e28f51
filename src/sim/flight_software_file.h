#pragma once
// sdr_parameters.txt: the plain parameters the run's flight software was built from (the factory's
// VehicleData and ReleaseSettings, chutesim/sdr/strategy_factory.h), written beside the time
// series so that a recorded run can be replayed into the flight software outside the simulator
// (examples/sdr_embed, the Python module). One "name value..." per line, numbers in the shortest
// form that reads back to the same double; a table is "table NAME POINTS" and then POINTS lines
// "x y". SI units, angles in radians, as the field names say; '#' starts a comment line.
#include <string>

#include "sim/flight_software.h"

namespace chutesim {

std::string flightSoftwareText(const FlightSoftwareData& data, const std::string& strategy);
// Written atomically; throws WriteError.
void writeFlightSoftwareFile(const Model& model, const std::string& strategy, const std::string& path);

}  // namespace chutesim
