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
world:
  collision_objects:
    - primitive_poses:
        - position: [0.5611696121362459, 0.9665629888093394, 0.1774510410991433]
          orientation: [0, 0, 0.4135759808023319, 0.9104696085556009]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.4135759808023319, 0.9104696085556009]
          position: [0.5739401697016679, 0.6898364158479507, 0.1774510410991433]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.4135759808023319, 0.9104696085556009]
          position: [0.2171043854058627, 0.7360001611069874, 0.1774510410991433]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, 0.4135759808023319, 0.9104696085556009]
          position: [0.8019536709383653, 0.8889976587376083, 0.09745104109914327]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.8019536709383653, 0.8889976587376083, 0.3974510410991433]
          orientation: [0, 0, 0.4135759808023319, 0.9104696085556009]
    - primitive_poses:
        - position: [1.178502032287463, 0.5600427506342192, 0.2474510410991432]
          orientation: [0, 0, 0.4135759808023319, 0.9104696085556009]
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      id: side_left
    - id: side_right
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4135759808023319, 0.9104696085556009]
          position: [0.4254053095892675, 1.217952566840997, 0.2474510410991432]
name: ""
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: panda