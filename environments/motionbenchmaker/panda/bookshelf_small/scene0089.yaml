world:
  collision_objects:
    - primitive_poses:
        - position: [0.9319347407774848, 0.4711529838593259, 0.1614994833295584]
          orientation: [0, 0, 0.1145764725572906, 0.9934144311093576]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.1145764725572906, 0.9934144311093576]
          position: [0.7632049960823294, 0.3143275463537933, 0.1614994833295584]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.1145764725572906, 0.9934144311093576]
          position: [0.6109862559097563, 0.08687643734910463, 0.1614994833295584]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitive_poses:
        - position: [1.087642291147595, 0.2443980470040941, 0.08149948332955834]
          orientation: [0, 0, 0.1145764725572906, 0.9934144311093576]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.1145764725572906, 0.9934144311093576]
          position: [1.087642291147595, 0.2443980470040941, 0.3814994833295584]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.1145764725572906, 0.9934144311093576]
          position: [1.201464212451612, -0.2424741849322343, 0.2314994833295582]
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, 0.1145764725572906, 0.9934144311093576]
          position: [0.973820369843577, 0.7312702789404225, 0.2314994833295582]
      id: side_right
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
robot_model_name: panda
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
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]