world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.2412506052639561, -1.164426388202974, 0.6799999999999999]
          orientation: [0, 0, -0.537853117277669, 0.8430385662795588]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1708022335781171, -0.9766237126818197, 0.6799999999999999]
          orientation: [0, 0, -0.537853117277669, 0.8430385662795588]
    - primitive_poses:
        - orientation: [0, 0, -0.537853117277669, 0.8430385662795588]
          position: [0.3505422325744111, -0.6725559216204416, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.537853117277669, 0.8430385662795588]
          position: [0.3623476033893284, -1.108151364546864, 0.08000000000000007]
      id: Can4
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5936999783562884, -0.7800987701983698, 0.08000000000000007]
          orientation: [0, 0, -0.537853117277669, 0.8430385662795588]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.537853117277669, 0.8430385662795588]
          position: [0.1237439389662442, -0.7779514271700617, 0.08000000000000007]
    - primitive_poses:
        - position: [0.6594329729849759, -0.9700927300580836, 0.3800000000000001]
          orientation: [0, 0, -0.537853117277669, 0.8430385662795588]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.09933666235760658, -1.009834500507195, 0.3800000000000001]
          orientation: [0, 0, -0.537853117277669, 0.8430385662795588]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2079522538221061, -0.7388189549873189, 0.3800000000000001]
          orientation: [0, 0, -0.537853117277669, 0.8430385662795588]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5807835290771808, -1.116912317711149, 0]
          orientation: [0, 0, -0.537853117277669, 0.8430385662795588]
    - primitive_poses:
        - orientation: [0, 0, -0.537853117277669, 0.8430385662795588]
          position: [0.5807835290771808, -1.116912317711149, 0.3]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5807835290771808, -1.116912317711149, 0.6000000000000001]
          orientation: [0, 0, -0.537853117277669, 0.8430385662795588]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5807835290771808, -1.116912317711149, 0.9000000000000001]
          orientation: [0, 0, -0.537853117277669, 0.8430385662795588]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.537853117277669, 0.8430385662795588]
          position: [0.1273526082184234, -1.327626341945843, 0.12]
    - primitive_poses:
        - position: [1.034214449935938, -0.9061982934764545, 0.12]
          orientation: [0, 0, -0.537853117277669, 0.8430385662795588]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
name: ""
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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