package Rig "A directory package: `hydrosim check` of any of its files loads it as the library would"
end Rig;
