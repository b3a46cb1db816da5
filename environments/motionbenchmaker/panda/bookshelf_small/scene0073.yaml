robot_model_name: panda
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
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
world:
  collision_objects:
    - primitive_poses:
        - position: [1.107159405312735, -0.5125037870338465, 0.1397615381037426]
          orientation: [0, 0, -0.3889713481322744, 0.9212498522833863]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.3889713481322744, 0.9212498522833863]
          position: [0.7450469770125154, -0.5858115000281553, 0.1397615381037426]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.5494636765930678, -0.4970693311657663, 0.1397615381037426]
          orientation: [0, 0, -0.3889713481322744, 0.9212498522833863]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitive_poses:
        - position: [0.9143964504757089, -0.8396142337612021, 0.05976153810374249]
          orientation: [0, 0, -0.3889713481322744, 0.9212498522833863]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_top
      primitive_poses:
        - orientation: [0, 0, -0.3889713481322744, 0.9212498522833863]
          position: [0.9143964504757089, -0.8396142337612021, 0.3597615381037426]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.5560566534663816, -1.188315524093363, 0.2097615381037424]
          orientation: [0, 0, -0.3889713481322744, 0.9212498522833863]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
    - id: side_right
      primitive_poses:
        - position: [1.272736247485036, -0.4909129434290412, 0.2097615381037424]
          orientation: [0, 0, -0.3889713481322744, 0.9212498522833863]
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
name: ""