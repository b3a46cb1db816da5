robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.6433686874134688, 0.7655564852157354]
          position: [0.2627572409980494, -0.8589151361414324, 0.3648464237797175]
    - id: Cube
      primitive_poses:
        - position: [0.6237184112881912, -0.7389176211850321, 0.4148464237797175]
          orientation: [-0, -0, -0.9481175922295132, 0.3179198504417591]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - position: [0.2642957370806335, -1.427271545703805, 0.4148464237797175]
          orientation: [0, 0, -0.7114145869520058, 0.7027725702330071]
      id: Object1
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, -0.4744961753127246, 0.8802575643603388]
          position: [0.142330349749873, -1.183375481801212, 0.4648464237797175]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - position: [0.4492071666228573, -0.5989641935363976, 0.4648464237797175]
          orientation: [0, 0, -0.3286023023677981, 0.9444683832074964]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitive_poses:
        - position: [-0.05924821819003473, -0.8559713481462826, 0.4648464237797175]
          orientation: [0, 0, -0.8035393139679556, 0.5952516870265109]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, -0.5941417883551942, 0.8043603268001795]
          position: [0.4913858448256186, -1.024742352452803, 0.4648464237797175]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.6433686874134688, 0.7655564852157354]
          position: [1.197072393744379, -1.397962602753946, -0.08515357622028252]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.042134276043813, -0.5113994748925368, -0.08515357622028252]
          orientation: [0, 0, -0.6433686874134688, 0.7655564852157354]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitive_poses:
        - position: [-0.4775468477716157, -1.690623491743905, -0.08515357622028252]
          orientation: [0, 0, -0.6433686874134688, 0.7655564852157354]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6433686874134688, 0.7655564852157354]
          position: [-0.6324849654721822, -0.804060363882496, -0.08515357622028252]
    - primitive_poses:
        - position: [0.2822937141360987, -1.101011483318221, 0.2648464237797175]
          orientation: [0, 0, -0.6433686874134688, 0.7655564852157354]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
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