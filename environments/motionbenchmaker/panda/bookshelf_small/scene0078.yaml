name: ""
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
allowed_collision_matrix:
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
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.3988683497054951, -1.06205364857651, 0.2471403600416276]
          orientation: [0, 0, -0.4105455216273463, 0.9118401036759296]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.4105455216273463, 0.9118401036759296]
          position: [0.4226490914917821, -0.7738697454292446, 0.2471403600416276]
    - primitive_poses:
        - position: [0.1647824259555477, -0.7350573806870773, 0.2471403600416276]
          orientation: [0, 0, -0.4105455216273463, 0.9118401036759296]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7426138221210722, -0.891264457799224, 0.1671403600416275]
          orientation: [0, 0, -0.4105455216273463, 0.9118401036759297]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7426138221210722, -0.891264457799224, 0.4671403600416276]
          orientation: [0, 0, -0.4105455216273463, 0.9118401036759297]
    - primitive_poses:
        - position: [0.3682619511167041, -1.222716832470954, 0.3171403600416274]
          orientation: [0, 0, -0.4105455216273463, 0.9118401036759297]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
    - primitive_poses:
        - position: [1.11696569312544, -0.5598120831274939, 0.3171403600416274]
          orientation: [0, 0, -0.4105455216273463, 0.9118401036759297]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]