fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.5473809454064985, 0.8368835645452048]
          position: [0.8332999758512645, 0.9791984912150471, 0.6799999999999999]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitive_poses:
        - position: [0.359406608853658, 0.9681875600106061, 0.6799999999999999]
          orientation: [0, 0, 0.5473809454064985, 0.8368835645452048]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.5473809454064985, 0.8368835645452048]
          position: [-0.03015114713041184, 0.920287545127124, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.4351453801810954, 1.153354556729462, 0.08000000000000007]
          orientation: [0, 0, 0.5473809454064985, 0.8368835645452048]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.5473809454064985, 0.8368835645452048]
          position: [0.7893162324315446, 0.7801415864533116, 0.08000000000000007]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.0005307049540200781, 0.906867052936833, 0.08000000000000007]
          orientation: [0, 0, 0.5473809454064985, 0.8368835645452048]
    - primitive_poses:
        - position: [0.2140503244056999, 1.250063336277069, 0.3800000000000001]
          orientation: [0, 0, 0.5473809454064985, 0.8368835645452048]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.5473809454064985, 0.8368835645452048]
          position: [0.2274216005255053, 1.025918878466516, 0.3800000000000001]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.0817529721083399, 0.8713397712387586, 0.3800000000000001]
          orientation: [0, 0, 0.5473809454064985, 0.8368835645452048]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.5226460533628913, 1.224228925382591, 0]
          orientation: [0, 0, 0.5473809454064984, 0.8368835645452048]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.5473809454064984, 0.8368835645452048]
          position: [0.5226460533628913, 1.224228925382591, 0.3]
    - primitive_poses:
        - position: [0.5226460533628913, 1.224228925382591, 0.6000000000000001]
          orientation: [0, 0, 0.5473809454064984, 0.8368835645452048]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.5473809454064984, 0.8368835645452048]
          position: [0.5226460533628913, 1.224228925382591, 0.9000000000000001]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_top
    - primitive_poses:
        - position: [0.9807401701188059, 1.023854824776703, 0.12]
          orientation: [0, 0, 0.5473809454064984, 0.8368835645452048]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.06455193660697668, 1.424603025988479, 0.12]
          orientation: [0, 0, 0.5473809454064984, 0.8368835645452048]
name: ""
allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]