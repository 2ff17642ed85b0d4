# The mission over Cyclone DDS: the bus, the node processes, their bad inputs. Every test
# here runs on loopback only, on a DDS domain of its own, bounded in time.
add_executable(test_distributed dds_bus_test.cpp)
target_link_libraries(test_distributed PRIVATE airground_distributed GTest::gtest_main airground_warnings)
gtest_discover_tests(test_distributed DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
# The default world as six processes (sim, uav, coordinator, gcs, ugv0, ugv1) at 4x, with
# a subscriber built only from ROS 2's message definitions (tests/dds) reading cmd_vel,
# scan and clock off the wire. Under the sanitizers (3x slower code) at real time: the sim
# does not wait for the nodes, and an instrumented UAV node does not keep up at 4x.
if(AIRGROUND_SANITIZE)
  set(_processes_rate 1)
else()
  set(_processes_rate 4)
endif()
add_test(NAME Processes.TheDefaultMissionSucceedsAsOneProcessPerNode
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/process_mission_test.py
                 --airground $<TARGET_FILE:airground> --domain 170 --rate ${_processes_rate}
                 --listener $<TARGET_FILE:airground_ros2_listener>)
# Each mission keeps a core busy: they never run two at a time (a starved node is a
# slower robot, not the behaviour under test).
set_tests_properties(Processes.TheDefaultMissionSucceedsAsOneProcessPerNode PROPERTIES TIMEOUT 600
                     RESOURCE_LOCK airground_processes)

# Bad input: one line each, non-zero exit.
airground_error_test(Node.UnknownRole 2 "^airground node: ROLE: unknown node role 'pilot'" node pilot)
airground_error_test(Node.UgvWithoutName 2 "^airground node: --name: a ugv node needs the name" node ugv)
airground_error_test(Node.UgvNameNotInTheWorld 2 "^airground node: --name: the world has no ground robot 'ugv9'"
                     node ugv --name ugv9)
airground_error_test(Node.DomainOutOfRange 2 "^airground node: --domain: domain id 233 is outside 0..232"
                     node sim --domain 233)
airground_error_test(Node.ConfigurationDoesNotParse 2
                     "^airground node sim: DDS: the Cyclone configuration .* does not make a domain: .*Bogus"
                     node sim --domain 171 --dds-config "<CycloneDDS><Bogus")
airground_error_test(Node.BadRemap 2 "^airground node: --remap: 'scan' is not FROM:=TO with two topic names" node coordinator --remap scan)
airground_error_test(Mission.ProcessesDomainOutOfRange 2 "^airground mission: --domain: domain id 400 is outside"
                     mission --processes --domain 400 --out mission_bad_domain)
# A node whose peers never appear says so after its timeout instead of hanging.
airground_error_test(Node.NoClockFromTheSim 3 "^airground node ugv0: no clock from the sim after 1 s"
                     node ugv --name ugv0 --domain 172 --loopback --peer-timeout 1)
airground_error_test(Node.SimWithoutItsPeers 3
                     "^airground node sim: after 1 s on DDS domain 173, still no node uav, coordinator, gcs, ugv0, ugv1"
                     node sim --domain 173 --loopback --peer-timeout 1)
set_tests_properties(Node.NoClockFromTheSim Node.SimWithoutItsPeers PROPERTIES TIMEOUT 30)

# Faults, each the default world at 4x on a domain of its own (docs/distributed.md). The
# reaching phase starts at about 105 s simulated; ugv1 is the robot that is busy then.
# Not under the sanitizers (see above): their code is the default run's, and the bus's
# fault handling is DdsBusTest's.
if(NOT AIRGROUND_SANITIZE)
set(_processes_test ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/process_mission_test.py
    --airground $<TARGET_FILE:airground> --rate 4)
add_test(NAME Processes.AGroundRobotKilledDuringReachingHandsItsTargetOn
         COMMAND ${_processes_test} --domain 174 --fault ugv1:kill@110 --lost ugv1@110)
add_test(NAME Processes.ThirtyPercentPacketLossOnEveryProcess
         COMMAND ${_processes_test} --domain 175 --dds-config
                 "<CycloneDDS><Domain><Internal><Test><XmitLossiness>300</XmitLossiness></Test></Internal></Domain></CycloneDDS>")
add_test(NAME Processes.TheCoordinatorKilledAndRestartedDuringReaching
         COMMAND ${_processes_test} --domain 176 --fault coordinator:restart@110)
add_test(NAME Processes.AGroundRobotsLinkCutForFiveSeconds
         COMMAND ${_processes_test} --domain 177 --fault ugv1:cut@108+5)
# The UAV lost during the coverage: the ground station ends the mission with that reason.
add_test(NAME Processes.TheUavLostEndsTheMission
         COMMAND ${_processes_test} --domain 178 --fault uav:kill@40 --expect-outcome uav_lost)
# --max-wall: the ground station ends the mission with that outcome, every node stops.
add_test(NAME Processes.TheWallClockLimitEndsTheMission
         COMMAND ${_processes_test} --domain 179 --max-wall 10 --expect-outcome wall_clock_limit)
set_tests_properties(Processes.TheWallClockLimitEndsTheMission Processes.TheUavLostEndsTheMission Processes.AGroundRobotKilledDuringReachingHandsItsTargetOn
  Processes.ThirtyPercentPacketLossOnEveryProcess Processes.TheCoordinatorKilledAndRestartedDuringReaching
  Processes.AGroundRobotsLinkCutForFiveSeconds PROPERTIES TIMEOUT 400 RESOURCE_LOCK airground_processes
  # Six processes at 4x real time on two cores: alone, so that no other test takes their
  # cores (beside a mission test, one robot under 30 % loss once lagged into an obstacle).
  RUN_SERIAL TRUE)
endif()
# The distributed run's options without --processes would be ignored: refused, naming both.
airground_error_test(Mission.RateWithoutProcessesIsRefused 2 "^airground mission: --rate requires --processes"
                     mission --rate 4 --out mission_rate_alone)
airground_error_test(Mission.FaultWithoutProcessesIsRefused 2 "^airground mission: --fault requires --processes"
                     mission --fault ugv1:kill@3 --out mission_fault_alone)
airground_error_test(BenchMission.DomainWithoutProcessesIsRefused 2 "^airground bench mission: --domain requires --processes"
                     bench mission --domain 3 --worlds 1)
airground_error_test(Mission.ProcessesBadFault 2 "^airground mission: --fault: 'ugv1:explode@3' is not NODE:kill@T"
                     mission --processes --fault ugv1:explode@3 --out mission_bad_fault)
airground_error_test(Mission.ProcessesFaultOnNoNode 2 "^airground mission: --fault: 'ugv7:kill@3': no node 'ugv7'"
                     mission --processes --fault ugv7:kill@3 --out mission_bad_fault)
