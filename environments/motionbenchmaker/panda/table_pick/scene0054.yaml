world:
  collision_objects:
    - primitive_poses:
        - position: [0.1553533687329816, 0.9008196999775003, 0.2497485507951553]
          orientation: [0, 0, 0.6325156714258058, 0.7745475617421839]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - primitive_poses:
        - position: [-0.2434841905397924, 0.8679529611267678, 0.2997485507951552]
          orientation: [0, 0, 0.7155987459385967, 0.698511585309154]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.7653348226283676, 0.6436323556755091]
          position: [0.3268273092423516, 1.331965550186374, 0.2997485507951552]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.665226825662348, 0.7466413264876222]
          position: [0.3931464590497747, 0.9927727543540211, 0.3497485507951552]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitive_poses:
        - orientation: [0, 0, 0.9195308238984614, 0.3930178925960201]
          position: [-0.09917763222654619, 0.8221377188333263, 0.3497485507951552]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.3946821456533991, 0.6564298891020548, 0.3497485507951552]
          orientation: [0, 0, 0.3534866999900974, 0.935439550655258]
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.5697033847834532, 0.8218503838085597]
          position: [0.05298994613889332, 1.159000762054657, 0.3497485507951552]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.6325156714258058, 0.7745475617421839]
          position: [-0.5544457855894478, 1.714976596634797, -0.2002514492048448]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6325156714258058, 0.7745475617421839]
          position: [-0.7343088513108196, 0.8331323487149564, -0.2002514492048448]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6325156714258058, 0.7745475617421839]
          position: [1.111260016036918, 1.375235250272206, -0.2002514492048448]
      id: table_leg_right_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6325156714258058, 0.7745475617421839]
          position: [0.9313969503155461, 0.4933910023523652, -0.2002514492048448]
      id: table_leg_right_front
    - primitive_poses:
        - position: [0.1884755823630492, 1.104183799493581, 0.1497485507951552]
          orientation: [0, 0, 0.6325156714258058, 0.7745475617421839]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda