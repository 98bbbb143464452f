// Links odyn::modelfile from the installed package: reads a model file (its path is the
// first argument) and runs its static analysis.
#include <iostream>

#include "odyn/io/ModelFile.h"
#include "odyn/system/KinematicAnalysis.h"

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  odyn::LoadedModel loaded = odyn::loadModelFile(argv[1]);
  odyn::Workspace ws(*loaded.model);
  odyn::State s = loaded.model->initialState();
  odyn::assemblePositions(*loaded.model, s, ws);
  std::cout << "odyn::modelfile consumer: " << loaded.name << ", " << loaded.model->numBodies() << " bodies\n";
  return loaded.model->numBodies() == 3 ? 0 : 1;  // models/four_bar.yaml: crank, coupler, rocker
}
