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
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.4661632131984018, 0.8846987389278576]
          position: [0.3546863244132762, 0.8644225587493815, 0.3076540511911187]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - position: [-0.1173657184508154, 0.9545836178442215, 0.3576540511911186]
          orientation: [0, 0, 0.5201188969558577, 0.8540938666384521]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      primitive_poses:
        - orientation: [0, 0, -0.01947443582758207, 0.9998103551920221]
          position: [0.6412451283445779, 1.339246136364118, 0.3576540511911186]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.3460144841806243, 0.9382291706919031]
          position: [0.5596991928054323, 0.8861569871307579, 0.4076540511911186]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.9123575762550202, 0.4093942513642136]
          position: [0.1032105602429847, 0.6886843628163297, 0.4076540511911186]
    - primitive_poses:
        - orientation: [0, 0, 0.222814316194777, 0.9748609031542161]
          position: [0.4267410131115082, 0.4144830995004571, 0.4076540511911186]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.06281200897958514, 0.9980253761943874]
          position: [0.3320823426255075, 1.172978818604927, 0.4076540511911186]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - position: [0.03654148259192742, 1.815303310182868, -0.1423459488088814]
          orientation: [0, 0, 0.4661632131984018, 0.8846987389278576]
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4661632131984018, 0.8846987389278576]
          position: [-0.4723038629970471, 1.072958097850736, -0.1423459488088814]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
      primitive_poses:
        - position: [1.438749105885953, 0.8541509907370268, -0.1423459488088814]
          orientation: [0, 0, 0.4661632131984018, 0.8846987389278576]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.9299037602969787, 0.1118057784048954, -0.1423459488088814]
          orientation: [0, 0, 0.4661632131984018, 0.8846987389278576]
      id: table_leg_right_front
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.4661632131984018, 0.8846987389278576]
          position: [0.4832226214444532, 0.9635545442938814, 0.2076540511911185]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]