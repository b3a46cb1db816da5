name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.2720226021137358, 0.5309171636028813, -0.3891629076614451]
          orientation: [0, 0, 0.4871159207225723, 0.8733373230193477]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - id: base
      primitive_poses:
        - position: [0.2514313688305331, 0.54363338191556, -0.4991629076614452]
          orientation: [0, 0, 0.4871159207225724, 0.8733373230193477]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitive_poses:
        - position: [0.4353340246755534, 0.8414249418583292, -0.1391629076614452]
          orientation: [0, 0, 0.4871159207225724, 0.8733373230193477]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      id: side_back
    - primitive_poses:
        - position: [0.3039749847862532, 0.6287166847563512, 0.4108370923385549]
          orientation: [-0.1865220363034738, 0.3344104533223995, 0.4499905001159524, 0.8067761328195746]
      id: side_cap
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitive_poses:
        - position: [0.0675287129855127, 0.2458418219727907, -0.2391629076614452]
          orientation: [0, 0, 0.4871159207225724, 0.8733373230193477]
      id: side_front
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.5492229287733025, 0.3597307260705396, -0.1391629076614452]
          orientation: [0, 0, 0.4871159207225724, 0.8733373230193477]
      id: side_left
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.4871159207225724, 0.8733373230193477]
          position: [-0.04636019111223615, 0.7275360377605804, -0.1391629076614452]
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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