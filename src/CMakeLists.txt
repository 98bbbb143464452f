add_library(odyn
  core/PObject.cpp
  core/InputFile.cpp
  math/Rotation.cpp
  math/TimeFunction.cpp
  math/Tables.cpp
  multibody/Body.cpp
  multibody/Constraint.cpp
  multibody/Force.cpp
  multibody/constraints/Joints.cpp
  multibody/constraints/Drivers.cpp
  multibody/forces/Forces.cpp
  system/Model.cpp
  system/Workspace.cpp
  system/Evaluation.cpp
  system/DofAnalysis.cpp
  system/AugmentedSystem.cpp
  system/KinematicAnalysis.cpp
  system/StaticEquilibrium.cpp
  system/DynamicSystem.cpp
  system/DaeSystem.cpp
  system/ElementRegistry.cpp
  system/SingularAccelerations.cpp
  system/PowertrainAssembly.cpp
  integrators/Integrator.cpp
  integrators/AdamsStepper.cpp
  integrators/PeceIntegrator.cpp
  integrators/IdaIntegrator.cpp
  models/ReferenceModels.cpp
  models/CvtPowertrain.cpp
  vehicle/MagicFormula.cpp
  vehicle/Tire.cpp
  vehicle/VehicleSensor.cpp
  vehicle/AeroDrag.cpp
  vehicle/Brake.cpp
  vehicle/RollingStart.cpp
  vehicle/TirFile.cpp
  powertrain/PowertrainElement.cpp
  powertrain/LossyTie.cpp
  powertrain/Driveline.cpp
  powertrain/LumpedVehicle.cpp
  powertrain/TorqueConverter.cpp
  powertrain/DriverAndEngine.cpp
  powertrain/ClutchAndCvt.cpp
  powertrain/WorkMeter.cpp
  powertrain/WheelDrive.cpp
  io/CsvWriter.cpp
  io/ResultWriter.cpp
)
add_library(odyn::odyn ALIAS odyn)
configure_file(${PROJECT_SOURCE_DIR}/include/odyn/version.h.in ${PROJECT_BINARY_DIR}/include/odyn/version.h @ONLY)
target_include_directories(odyn PUBLIC
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(odyn PUBLIC cxx_std_20)
target_link_libraries(odyn PUBLIC Eigen3::Eigen
  PRIVATE KLU::KLU SUNDIALS::ida SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
          SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu $<BUILD_INTERFACE:odyn_warnings>)
set_target_properties(odyn PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Model files: a separate target, so the core never sees yaml-cpp.
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
add_library(odyn_modelfile io/ModelFile.cpp io/UrdfImport.cpp)
add_library(odyn::modelfile ALIAS odyn_modelfile)
target_include_directories(odyn_modelfile PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(odyn_modelfile PUBLIC odyn PRIVATE yaml-cpp ${urdfdom_LIBRARIES} $<BUILD_INTERFACE:odyn_warnings>)
