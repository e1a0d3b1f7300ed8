<?xml version="1.0" encoding="utf-8"?>
<!-- Depth of field: a thin-lens camera focused on the sphere, the cube behind it out of focus. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="width" value="48"/>
    <default name="height" value="32"/>
    <default name="aperture" value="0.15"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="thinlens">
        <float name="fov" value="40"/>
        <float name="aperture_radius" value="$aperture"/>
        <float name="focus_distance" value="3.3"/>
        <transform name="to_world">
            <lookat origin="0, 1, 4" target="0, 0.5, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$width"/><integer name="height" value="$height"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <include filename="sensors-stage.xml"/>
</scene>
