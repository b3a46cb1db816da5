robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.4713326077237018, 0.4239410701686475, -0.3715217364373354]
          orientation: [0, 0, 0.2190709602671736, 0.9757089291215995]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.5249784599455037, 0.3104982285254627, -0.4815217364373355]
          orientation: [0, 0, 0.2190709602671736, 0.9757089291215995]
      id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - id: side_back
      primitive_poses:
        - orientation: [0, 0, 0.2190709602671736, 0.9757089291215995]
          position: [0.8413840000028365, 0.4601228729562097, -0.1215217364373354]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitive_poses:
        - orientation: [-0.08388467686167571, 0.3736096657019186, 0.2023745206793429, 0.901345512032827]
          position: [0.6153800428190274, 0.3532481269342475, 0.4284782635626646]
      id: side_cap
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - id: side_front
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2190709602671736, 0.9757089291215995]
          position: [0.2085729198881708, 0.1608735840947156, -0.2215217364373355]
    - primitive_poses:
        - orientation: [0, 0, 0.2190709602671736, 0.9757089291215995]
          position: [0.6746031043762508, -0.005907311531870241, -0.1215217364373354]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
    - primitive_poses:
        - position: [0.3753538155147567, 0.6269037685827956, -0.1215217364373354]
          orientation: [0, 0, 0.2190709602671736, 0.9757089291215995]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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
robot_model_name: panda