# GRPO states weighted towards stopping (model/weights/README.md, stage U): navtrain's 1,080
# scenarios plus navtrain_speed_stop's 270 (180 stopped_vehicle and 90 stop_and_go on instances
# 1100.., which no other suite draws), so 270 of its 1,350 scenarios meet a standing car and 180
# a lead that stops and goes (navtrain: 90 and 90 of 1,080). It includes the two suites, so
# its scenarios are theirs in their order (a test checks it).
name: navtrain_mix
include: [navtrain.yaml, navtrain_speed_stop.yaml]
