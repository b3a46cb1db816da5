robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.7633661927728594, 0.5664091466271479, 0.2502855550186764]
          orientation: [0, 0, 0.2112475627080855, 0.9774325896193014]
    - primitive_poses:
        - orientation: [0, 0, -0.3409132710008381, 0.9400947514242961]
          position: [0.4789627264811256, 0.864098471433927, 0.3002855550186764]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - primitive_poses:
        - position: [1.253862165110366, 0.7434114977699611, 0.3002855550186764]
          orientation: [0, 0, -0.3900570585915147, 0.9207906879649336]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - position: [0.9852139822315471, 0.3450480517663022, 0.3502855550186764]
          orientation: [0, 0, 0.6599523179778044, 0.7513074856513298]
    - id: Object3
      primitive_poses:
        - position: [0.4731583023676676, 0.656578707912823, 0.3502855550186764]
          orientation: [0, 0, 0.7782563101294961, 0.627946745945563]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitive_poses:
        - orientation: [0, 0, 0.7326066943562797, 0.6806522102985965]
          position: [0.7002388579511316, 0.1822199025892647, 0.3502855550186764]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - primitive_poses:
        - position: [0.874065867432252, 0.7294366998004932, 0.3502855550186764]
          orientation: [0, 0, -0.3431247100305639, 0.9392898558839233]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitive_poses:
        - orientation: [0, 0, 0.2112475627080855, 0.9774325896193014]
          position: [0.9750800973293795, 1.556312522166104, -0.1997144449813236]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - primitive_poses:
        - position: [0.155406056279571, 1.18464806808275, -0.1997144449813236]
          orientation: [0, 0, 0.2112475627080855, 0.9774325896193014]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.677112955042381, 0.008039333516466074, -0.1997144449813236]
          orientation: [0, 0, 0.2112475627080855, 0.9774325896193014]
    - primitive_poses:
        - orientation: [0, 0, 0.2112475627080855, 0.9774325896193014]
          position: [0.8574389139925722, -0.3636251205668876, -0.1997144449813236]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2112475627080855, 0.9774325896193014]
          position: [0.916259505660976, 0.5963437007996082, 0.1502855550186764]