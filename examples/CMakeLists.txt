# One folder per example; each also runs as a short test at a tiny size.
add_executable(settle settle/main.cpp)
target_link_libraries(settle PRIVATE pipedem::pipedem pipedem_warnings)
set_target_properties(settle PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/settle)
add_test(NAME example_settle COMMAND settle --n 4 --steps 400 --out ${CMAKE_CURRENT_BINARY_DIR}/settle/test_out)

add_executable(soil_springs soil_springs/main.cpp)
target_link_libraries(soil_springs PRIVATE pipedem::pipedem pipedem_warnings)
set_target_properties(soil_springs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/soil_springs)
add_test(NAME example_soil_springs COMMAND soil_springs --elements-002 56 --elements-003 30 --increments 10
         --out ${CMAKE_CURRENT_BINARY_DIR}/soil_springs/test_out)

add_executable(fault_types fault_types/main.cpp)
target_link_libraries(fault_types PRIVATE pipedem::pipedem pipedem_warnings)
set_target_properties(fault_types PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fault_types)
# (the fault at a fixed 0.15 s: the direction is under test, not the ground's rest)
add_test(NAME example_fault_types COMMAND fault_types --scale 0.06 --settle 0.15 --settle-max 0.15 --offset 0.03 --burial 0.3 --check
         --out ${CMAKE_CURRENT_BINARY_DIR}/fault_types/test_out)
# resumed from a checkpoint taken after the friction is switched on, while the run waits for the
# ground to come to rest (at most 0.3 s), the run ends where it would have
add_test(NAME example_fault_types_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/common/resume_test.sh $<TARGET_FILE:fault_types>
                 ${CMAKE_CURRENT_BINARY_DIR}/fault_types/resume_test checkpoint.bin profile_dem.csv,fault_types.csv,node_force_displacement.csv,fault_types.pvd,pipe.pvd
                 --scale 0.06 --settle 0.15 --settle-max 0.3 --offset 0.03 --burial 0.3 --checkpoint-every 0.1)

add_executable(reverse_fault reverse_fault/main.cpp)
target_link_libraries(reverse_fault PRIVATE pipedem::pipedem pipedem_warnings)
set_target_properties(reverse_fault PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/reverse_fault)

# the physics direction at a tiny size: 45 deg compresses the pipe at least 10 % more than 61 deg, on the foot wall
# (the fixed start: the packing's bed is brought to rest on the pipe when it is built)
add_test(NAME example_reverse_fault COMMAND reverse_fault --length 1.2 --width 0.3 --height 0.5 --burial 0.25 --offsets 0.05 --check
         --out ${CMAKE_CURRENT_BINARY_DIR}/reverse_fault/test_out)
# SIGINT in each phase of the packing's build (the pour, the bed brought to rest on the held pipe):
# resumed from the pour's checkpoint, the packing of a run never stopped
add_test(NAME example_reverse_fault_pour_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/common/pour_resume_test.sh $<TARGET_FILE:reverse_fault>
                 ${CMAKE_CURRENT_BINARY_DIR}/reverse_fault/pour_resume_test "packing:|the bed on the pipe"
                 --length 0.72 --width 0.3 --height 0.45 --burial 0.2 --offsets 0.005 --dip 61)

# resumed from a checkpoint taken while the bed lies still (at 0.09 s; the fault starts at the
# 0.1 s cap): the series, the profile at the offset and the frame lists (the observer's, carried in
# the checkpoint) come out as if never stopped
add_test(NAME example_reverse_fault_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/common/resume_test.sh $<TARGET_FILE:reverse_fault>
                 ${CMAKE_CURRENT_BINARY_DIR}/reverse_fault/resume_test dip61_checkpoint.bin
                 dip61_series.csv,profile_dip61_offset50mm.csv,dip61.pvd,dip61_pipe.pvd
                 --length 1.2 --width 0.3 --height 0.5 --burial 0.25 --offsets 0.05 --dip 61 --settle-max 0.1 --checkpoint-every 0.09)

# the full scale's workflow: one process a dip into one --out, then --report from their profiles
# (the fault at a fixed 0.05 s: the workflow is under test, not the bedding)
add_test(NAME example_reverse_fault_report
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reverse_fault/report_test.sh $<TARGET_FILE:reverse_fault>
                 ${CMAKE_CURRENT_BINARY_DIR}/reverse_fault/report_test --length 1.2 --width 0.3 --height 0.5 --burial 0.25 --offsets 0.05
                 --settle-max 0.05)

add_executable(axial_pullout axial_pullout/main.cpp)
target_link_libraries(axial_pullout PRIVATE pipedem::pipedem pipedem_warnings)
set_target_properties(axial_pullout PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/axial_pullout)
# the direction at a tiny size: the dense soil's peak F'_A at least 10 % above the ASCE (1984) value
add_test(NAME example_axial_pullout COMMAND axial_pullout --length 0.2 --width 0.8 --bedding 0.35 --cover 0.5 --pull 0.01
         --d-min 0.04 --d-max 0.06 --check --out ${CMAKE_CURRENT_BINARY_DIR}/axial_pullout/test_out)
# the same with paper 004's zone 1, a ring of finer grains about the pipe
add_test(NAME example_axial_pullout_fine_zone COMMAND axial_pullout --length 0.2 --width 0.8 --bedding 0.35 --cover 0.5 --pull 0.01
         --d-min 0.04 --d-max 0.06 --fine-zone 0.05 --check --out ${CMAKE_CURRENT_BINARY_DIR}/axial_pullout/fine_zone_out)
# resumed from a checkpoint taken part way through the pull: the curve, its peak and the radial
# pressures at rest and at the peak (the observer's, carried in the checkpoint) come out as if never stopped
add_test(NAME example_axial_pullout_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/common/resume_test.sh $<TARGET_FILE:axial_pullout>
                 ${CMAKE_CURRENT_BINARY_DIR}/axial_pullout/resume_test checkpoint.bin pullout.csv,radial_pressure.csv,axial_pullout.pvd,pipe.pvd
                 --length 0.2 --width 0.8 --bedding 0.35 --cover 0.5 --pull 0.01 --d-min 0.04 --d-max 0.06 --checkpoint-every 0.15)
# SIGINT in each phase of the packing's build (the growth, the shrinking, the settling with the pipe
# held, the pipe let down): resumed from the pour's checkpoint, the packing of a run never stopped
add_test(NAME example_axial_pullout_pour_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/common/pour_resume_test.sh $<TARGET_FILE:axial_pullout>
                 ${CMAKE_CURRENT_BINARY_DIR}/axial_pullout/pour_resume_test "packing (|radius expansion:|pressure on the pipe|the pipe let down"
                 --length 0.2 --width 0.8 --bedding 0.35 --cover 0.5 --pull 0.01 --d-min 0.04 --d-max 0.06)
# a run from the packing file another run built and saved equals that run, byte for byte
add_test(NAME example_axial_pullout_packing_reuse
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/common/packing_reuse_test.sh $<TARGET_FILE:axial_pullout>
                 ${CMAKE_CURRENT_BINARY_DIR}/axial_pullout/packing_reuse_test pullout.csv,radial_pressure.csv
                 --length 0.2 --width 0.8 --bedding 0.35 --cover 0.5 --pull 0.01 --d-min 0.04 --d-max 0.06)

add_executable(strike_slip strike_slip/main.cpp)
target_link_libraries(strike_slip PRIVATE pipedem::pipedem pipedem_warnings)
set_target_properties(strike_slip PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/strike_slip)
# the direction at a tiny size: tension at least 10 % above compression, the largest force growing with slip
add_test(NAME example_strike_slip COMMAND strike_slip --width 0.2 --height 0.14 --grain-d 0.02 --slip 0.02 --check --energy
         --out ${CMAKE_CURRENT_BINARY_DIR}/strike_slip/test_out)
# a run from the packing file another run built and saved equals that run, byte for byte
add_test(NAME example_strike_slip_packing_reuse
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/common/packing_reuse_test.sh $<TARGET_FILE:strike_slip>
                 ${CMAKE_CURRENT_BINARY_DIR}/strike_slip/packing_reuse_test strike_slip.csv,profile.csv,node_force_displacement.csv
                 --width 0.2 --height 0.14 --grain-d 0.02 --slip 0.02)
# SIGINT writes a checkpoint and exits cleanly; the resumed run ends where an uninterrupted one does
add_test(NAME example_strike_slip_interrupt
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/strike_slip/interrupt_test.sh $<TARGET_FILE:strike_slip>
                 ${CMAKE_CURRENT_BINARY_DIR}/strike_slip/interrupt_test)

add_executable(geohazards geohazards/main.cpp)
target_link_libraries(geohazards PRIVATE pipedem::pipedem pipedem_warnings)
set_target_properties(geohazards PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/geohazards)
# the direction at a tiny size: crown tension near the fault on the rising side at least 10 % above the compression
# (26-32 mm grains, the box as narrow as they allow, D + 4 d_max: 4,664 grains)
add_test(NAME example_geohazards COMMAND geohazards --width 0.18 --d-min 0.026 --d-max 0.032 --check
         --out ${CMAKE_CURRENT_BINARY_DIR}/geohazards/test_out)
# the landslide's direction at a tiny size: the slide-facing springline most compressed in the
# zone's middle, more than 10 % beyond its compression outside the zone
add_test(NAME example_geohazards_landslide COMMAND geohazards --hazard landslide --d-min 0.026 --d-max 0.032 --check
         --out ${CMAKE_CURRENT_BINARY_DIR}/geohazards/test_landslide)
# the soil in triaxial compression at a tiny size: the peak deviator grows with the confining
# pressure by at least 10 %, and each peak friction angle lies between 15 and 75 deg (--check, in the
# uninterrupted run); resumed from its last checkpoint (in the second test's compression, the first
# test's result in the checkpoint), the run writes the same curves, peaks and frames
add_test(NAME example_geohazards_triaxial
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/common/resume_test.sh $<TARGET_FILE:geohazards>
                 ${CMAKE_CURRENT_BINARY_DIR}/geohazards/test_triaxial checkpoint.bin
                 triaxial.csv,triaxial_peaks.csv,triaxial_1000pa.pvd,triaxial_4000pa.pvd,triaxial_4000pa_2.vtu
                 --triaxial --d-min 0.02 --d-max 0.024 --sample-width 0.12 --confining 1000,4000 --axial-strain 0.03 --check
                 --checkpoint-every 0.05)
# resumed from a checkpoint taken after the bonds are made, the run ends where it would have
add_test(NAME example_geohazards_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/common/resume_test.sh $<TARGET_FILE:geohazards>
                 ${CMAKE_CURRENT_BINARY_DIR}/geohazards/resume_test checkpoint.bin profile_end_total.csv,profile_end.csv,geohazards.csv,geohazards.pvd,pipe.pvd
                 --width 0.18 --d-min 0.026 --d-max 0.032 --uplift 0.02 --checkpoint-every 0.07)
# a run from the packing file another run built and saved equals that run, byte for byte
add_test(NAME example_geohazards_packing_reuse
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/common/packing_reuse_test.sh $<TARGET_FILE:geohazards>
                 ${CMAKE_CURRENT_BINARY_DIR}/geohazards/packing_reuse_test profile_end_total.csv,profile_end.csv,geohazards.csv
                 --width 0.18 --d-min 0.026 --d-max 0.032 --uplift 0.02)

# what a scene does not need is left out of its binary: the settle scene includes pipedem.hpp whole
# but links no beam code (strike_slip is the control that must carry some)
add_test(NAME settle_carries_no_beam_code
         COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:settle> -DCONTROL=$<TARGET_FILE:strike_slip> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)

# each example's --full is the paper's scene: its parameters, printed before the pour (--dry-run),
# against the values of the papers' tables (docs/<example>.md lists them). Caught: reverse_fault's
# --full kept the scaled 3-6 cm grains where paper 000's table 1 has 2-6 cm.
function(full_parameters_test example regex)
  add_test(NAME example_full_parameters_${example} COMMAND ${example} --full --dry-run --out ${CMAKE_CURRENT_BINARY_DIR}/${example}/dry_run)
  set_tests_properties(example_full_parameters_${example} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
full_parameters_test(reverse_fault
  "ground 12\\.00 x 0\\.80 x 2\\.00 m, grains 20-60 mm of [0-9]+ kg/m\\^3 \\(kn 1\\.59e\\+06 N/m, kt 4\\.53e\\+05 N/m, cn 853 N s/m, ct 456 N s/m, mu 0\\.5\\), pipe 0\\.1778/0\\.1690 m in 100 elements at depth [0-9.]+ m, hanging wall up the dip at 1 m/s to 0\\.40 m")
full_parameters_test(strike_slip
  "box 0\\.80 x 0\\.30 m \\(periodic along y\\), ground 0\\.295 m of 10\\.0 mm grains of 2500 kg/m\\^3, kn 100 N/m, kt 30 N/m, cn 0\\.3, ct 0\\.17 N s/m \\(as printed\\), mu 0\\.5, k_r 30 N m/rad, alpha [0-9.]+; pipe D 0\\.050 m t [0-9.]+ m E [-+0-9.e]+ Pa, 16 corotational elements at z = [0-9.]+ m; slip [0-9]+ mm, each half at 50 mm/s")
full_parameters_test(fault_types
  "reverse fault, scale 1\\.00\\): box 14\\.00 x 1\\.00 m, [0-9]+ grains of 40 mm, pipe D 0\\.125 m at z = 0\\.40 m \\(burial 0\\.60 m\\), [0-9]+ elements, offset 0\\.30 m at 0\\.5 m/s")
full_parameters_test(geohazards
  "sandbox 1\\.50 x 0\\.50 m, 0\\.50 m of grains [0-9]+-[0-9]+ mm .* at z = 0\\.20 m \\(burial 0\\.30 m\\); the right block \\(x > 1\\.00 m\\) rises 100 mm")
full_parameters_test(axial_pullout
  "pipe D 0\\.457 m t [0-9.]+ m pulled at 50 mm/s to 200 mm; grains [0-9]+-[0-9]+ mm, 2720 kg/m\\^3, E 150 MPa, K_T/K_N 0\\.7, phi 35 deg, beta_r 0\\.15, eta_r 1\\.0, damping 0\\.2")
